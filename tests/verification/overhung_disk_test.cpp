// Gyroscopic whirl of a rigid disk on a massless clamped Euler–Bernoulli cantilever against the
// quartic frequency equation (tests/data/reference_cases/closed_form_overhung_disk_4dof.json,
// after Friswell et al. 2010 ch. 3 / Genta). One EB element with a shaft density 1e-9 of steel's
// makes the shaft massless to ~1e-10; the clamp springs (1e6 × the beam's) add ~1e-6, so the
// tolerance is 1e-5 relative.
#include <gtest/gtest.h>

#include "rubdyn/analysis/campbell.hpp"
#include "rubdyn/core/units.hpp"
#include "rubdyn/elements/rigid_disk.hpp"
#include "rubdyn/elements/spring_damper.hpp"
#include "rubdyn/elements/timoshenko_shaft.hpp"
#include "support/reference_case.hpp"

namespace rubdyn {
namespace {

constexpr double kTolerance = 1e-5;

RotorModel overhung_rotor(const nlohmann::json& m) {
  const double L = m["L_m"].get<double>();
  const ShaftSection s{m["d_m"].get<double>(), 0.0};
  const Material massless{"massless steel", m["E_Pa"].get<double>(), 81.2e9, 7810.0 * 1e-9};
  std::vector<std::shared_ptr<const Element>> elements;
  elements.push_back(std::make_shared<TimoshenkoShaft>(0, 1, L, s, massless, std::nullopt));
  elements.push_back(std::make_shared<RigidDisk>(
      1, DiskProperties{m["disk_m_kg"].get<double>(), m["disk_Ip_kg_m2"].get<double>(),
                        m["disk_Id_kg_m2"].get<double>()}));
  const double EI = m["EI_Nm2"].get<double>();
  SupportCoefficients clamp;
  for (int i = 0; i < 6; ++i) clamp.stiffness(i, i) = 1e6 * (i < 3 ? EI / (L * L * L) : EI / L);
  elements.push_back(std::make_shared<SpringDamper>(0, clamp));
  return RotorModel("overhung disk", UnitSystem::SI, {{0, 0.0}, {1, L}}, std::move(elements),
                    NoDamping{});
}

class OverhungDisk : public ::testing::Test {
 protected:
  nlohmann::json ref = test::load_reference_case("closed_form_overhung_disk_4dof.json");
  ModalSolver solver{build_linear_system(overhung_rotor(ref["model"])), ModalOptions{}};
};

TEST_F(OverhungDisk, ForwardAndBackwardWhirlFrequenciesVsSpeed) {
  for (const auto& row : ref["expected"]["whirl_table"]) {
    const double rpm = row["speed_rpm"].get<double>();
    const ModalResult r = solver.solve(rpm_to_rad_s(rpm));
    std::vector<double> forward, backward;
    for (const Mode& m : r.modes) {
      if (m.kind != ModeKind::Lateral || m.rigid_body) continue;
      // At rest the pairs are repeated (whirl undetermined): both lists get each value once.
      if (m.whirl == Whirl::Forward || m.whirl == Whirl::Undetermined)
        forward.push_back(m.damped_frequency);
      if (m.whirl == Whirl::Backward || m.whirl == Whirl::Undetermined)
        backward.push_back(m.damped_frequency);
    }
    if (rpm == 0) {  // each repeated value was pushed twice per list
      forward.erase(std::unique(forward.begin(), forward.end(),
                                [](double a, double b) { return std::abs(a - b) < 1e-6 * a; }),
                    forward.end());
      backward = forward;
    }
    SCOPED_TRACE(::testing::Message() << rpm << " rpm");
    for (std::size_t i = 0; i < 2; ++i) {
      const double wf = row["forward_rad_s"][i].get<double>();
      const double wb = row["backward_rad_s"][i].get<double>();
      ASSERT_GT(forward.size(), i);
      ASSERT_GT(backward.size(), i);
      EXPECT_NEAR(forward[i], wf, kTolerance * wf);
      EXPECT_NEAR(backward[i], wb, kTolerance * wb);
    }
  }
}

TEST_F(OverhungDisk, CriticalSpeedsFromTheCampbellDiagram) {
  CampbellOptions options;
  for (int k = 0; k <= 60; ++k) options.speeds.push_back(1500.0 * k / 60);  // rad/s
  options.modes = 4;
  const CampbellResult r = campbell_diagram(solver, options);
  std::vector<double> forward, backward;
  for (const CriticalSpeed& c : r.critical_speeds) {
    EXPECT_TRUE(c.refined);
    if (c.kind != ModeKind::Lateral) continue;  // the disk's torsional mode crosses 1x/rev too
    (c.whirl == Whirl::Forward ? forward : backward).push_back(c.speed);
  }
  const auto& want_f = ref["expected"]["forward_critical_speeds_rad_s"];
  const auto& want_b = ref["expected"]["backward_critical_speeds_rad_s"];
  ASSERT_EQ(forward.size(), want_f.size());
  ASSERT_EQ(backward.size(), want_b.size());
  for (std::size_t i = 0; i < forward.size(); ++i)
    EXPECT_NEAR(forward[i], want_f[i].get<double>(), kTolerance * want_f[i].get<double>());
  for (std::size_t i = 0; i < backward.size(); ++i)
    EXPECT_NEAR(backward[i], want_b[i].get<double>(), kTolerance * want_b[i].get<double>());
  EXPECT_GT(r.min_tracking_mac, 0.9);
}

}  // namespace
}  // namespace rubdyn
