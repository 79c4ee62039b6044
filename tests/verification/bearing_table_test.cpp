// Supports whose coefficients follow the speed (SpringDamper's speed table, a fluid-film
// bearing's as ROSS takes them): a Jeffcott rotor, a disk of mass m whose tilts and axial and
// torsional DOFs are fixed, on a bearing with kxx(Ω), kyy(Ω), cxx(Ω), cyy(Ω) linear between two
// table speeds. Closed forms at every speed Ω (no gyroscopic coupling is left):
// - the lateral frequencies ω_x = √(kxx(Ω)/m) and ω_y = √(kyy(Ω)/m) (undamped);
// - the 1×/rev critical speed in x, where Ω² m = kxx(Ω) = a + b Ω: Ω = (b + √(b² + 4ma))/(2m);
// - the unbalance response in x, |X| = U Ω² / |kxx(Ω) − m Ω² + i Ω cxx(Ω)|, from the frequency
//   domain and from the transient at a constant speed settled on its steady orbit.
#include <gtest/gtest.h>

#include <cmath>
#include <complex>
#include <memory>
#include <numbers>

#include "rubdyn/core/units.hpp"
#include "rubdyn/io/model_reader.hpp"
#include "rubdyn/io/model_writer.hpp"
#include "rubdyn/io/study_reader.hpp"
#include "rubdyn/study/analyses.hpp"
#include "rubdyn/study/run.hpp"
#include "support/test_models.hpp"

namespace rubdyn {
namespace {

// SI: a 10 kg disk; kxx from 1e6 N/m at 0 rpm to 3e6 at 6000 rpm (a + b Ω), kyy twice kxx.
constexpr double kMass = 10.0, kSlowRpm = 0.0, kFastRpm = 6000.0;
constexpr double kKxxSlow = 1e6, kKxxFast = 3e6, kCxxSlow = 200.0, kCxxFast = 600.0;

const std::string kModel = test::jeffcott_model(
    "speed_rpm = [0.0, 6000.0]\nkxx = [1e6, 3e6]\nkyy = [2e6, 6e6]\ncxx = [200.0, 600.0]\n"
    "cyy = [400.0, 1200.0]\n");

double kxx(double speed) {  // linear in Ω between the table's speeds
  const double s = speed / rpm_to_rad_s(kFastRpm - kSlowRpm);
  return kKxxSlow + s * (kKxxFast - kKxxSlow);
}
double cxx(double speed) {
  const double s = speed / rpm_to_rad_s(kFastRpm - kSlowRpm);
  return kCxxSlow + s * (kCxxFast - kCxxSlow);
}

TEST(BearingTables, ModesFollowTheCoefficientsAtEachSpeed) {
  std::string undamped = kModel;
  for (const char* c : {"cxx = [200.0, 600.0]\n", "cyy = [400.0, 1200.0]\n"})
    undamped.erase(undamped.find(c), std::string(c).size());
  const RotorModel model = read_model_string(undamped, "jeffcott.toml");
  for (double rpm : {0.0, 1500.0, 4200.0, 6000.0, 8000.0}) {  // 8000: held at the last speed
    const double speed = rpm_to_rad_s(std::min(rpm, kFastRpm));
    const ModalResult r = modes(model, rpm_to_rad_s(rpm));
    ASSERT_GE(r.modes.size(), 2u);
    const double wx = std::sqrt(kxx(speed) / kMass), wy = std::sqrt(2 * kxx(speed) / kMass);
    // Two DOFs solved densely: rounding (measured 2e-16).
    EXPECT_NEAR(r.modes[0].natural_frequency / wx, 1.0, 1e-12) << rpm << " rpm";
    EXPECT_NEAR(r.modes[1].natural_frequency / wy, 1.0, 1e-12) << rpm << " rpm";
  }
}

TEST(BearingTables, TheCriticalSpeedIsWhereTheSpeedMeetsItsOwnFrequency) {
  std::string undamped = kModel;
  for (const char* c : {"cxx = [200.0, 600.0]\n", "cyy = [400.0, 1200.0]\n"})
    undamped.erase(undamped.find(c), std::string(c).size());
  const RotorModel model = read_model_string(undamped, "jeffcott.toml");
  CampbellOptions options;
  for (int i = 0; i <= 30; ++i) options.speeds.push_back(rpm_to_rad_s(200.0 * i));
  options.modes = 2;
  const CampbellResult c = campbell(model, options);
  // kxx(Ω) = a + b Ω: m Ω² = a + b Ω, at 369 rad/s (3527 rpm). In y, ω_y runs from 447 to
  // 775 rad/s over speeds up to 628 rad/s (6000 rpm): no crossing there.
  const double a = kKxxSlow, b = (kKxxFast - kKxxSlow) / rpm_to_rad_s(kFastRpm);
  const double expected = (b + std::sqrt(b * b + 4 * kMass * a)) / (2 * kMass);
  ASSERT_EQ(c.critical_speeds.size(), 1u);
  EXPECT_TRUE(c.critical_speeds[0].refined);
  // A refined crossing is solved to the eigenvalue's rounding: 1e-9 (measured: equal).
  EXPECT_NEAR(c.critical_speeds[0].speed / expected, 1.0, 1e-9);
  // At rest the constant model would have its criticals at √(k(0)/m): 316 and 447 rad/s.
  EXPECT_GT(c.critical_speeds[0].speed, std::sqrt(kKxxSlow / kMass) * 1.1);
}

double closed_form_amplitude(double speed, double U) {
  return U * speed * speed /
         std::abs(std::complex<double>(kxx(speed) - kMass * speed * speed, speed * cxx(speed)));
}

TEST(BearingTables, TheUnbalanceResponseTakesTheCoefficientsAtItsSpeed) {
  const RotorModel model = read_model_string(kModel, "jeffcott.toml");
  const std::vector<Unbalance> unbalance = {{model.node_index(1), 1e-3, 0.0, 0.0}};
  const std::vector<double> speeds = {rpm_to_rad_s(1000), rpm_to_rad_s(3520), rpm_to_rad_s(5000)};
  const UnbalanceResponse r = rubdyn::unbalance(model, unbalance, speeds);
  for (std::size_t k = 0; k < speeds.size(); ++k)
    EXPECT_NEAR(std::abs(r.amplitudes[k][global_dof(model.node_index(1), Dof::Ux)]) /
                    closed_form_amplitude(speeds[k], 1e-3),
                1.0, 1e-10)
        << speeds[k];
}

TEST(BearingTables, TheTransientSettlesOnTheOrbitOfTheCoefficientsAtItsSpeed) {
  // 2000 rpm (209 rad/s), well below the x mode (408 rad/s there): kxx = 1.67e6 N/m, cxx = 333
  // N·s/m, decay time 2m/c = 0.06 s, so 1.2 s is 20 of them. Newmark at 400 steps a turn,
  // (ωh)²/12 = 2e-5, and the sampled peak, 1 − cos(π/400) = 3e-5: tolerance 1e-4 (measured
  // 4e-6). Near the resonance, at 5000 rpm, the same run is off by 1.3e-4: the scheme's period
  // error is amplified there. The bearing's recorded load in x is kxx(Ω) x + cxx(Ω) ẋ at that
  // speed.
  const RotorModel model = read_model_string(kModel, "jeffcott.toml");
  const double speed = rpm_to_rad_s(2000), U = 1e-3;
  const Study study = test::unbalanced_at_constant_speed(model, speed, U, 1.2, 400);
  const TransientResult r = run(build(study), study.transient);
  ASSERT_EQ(r.status, TransientResult::Status::Completed) << r.message;
  const Matrix& probe = r.probe_displacement[0];
  const Index rows = probe.rows(), turn = 400;
  double largest = 0;
  for (Index i = rows - turn; i < rows; ++i) largest = std::max(largest, std::abs(probe(i, 0)));
  EXPECT_NEAR(largest / closed_form_amplitude(speed, U), 1.0, 1e-4);
  ASSERT_EQ(r.supports.size(), 1u);
  const Index last = rows - 1;
  const double x = probe(last, 0), v = r.probe_velocity[0](last, 0);
  EXPECT_NEAR(r.supports[0].load(last, 0), kxx(speed) * x + cxx(speed) * v,
              1e-9 * kxx(speed) * largest);
}

}  // namespace
}  // namespace rubdyn
