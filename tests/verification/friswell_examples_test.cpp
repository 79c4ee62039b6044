// Published verification: Friswell, Penny, Garvey & Lees, "Dynamics of Rotating Machines" (CUP
// 2010), Examples 5.9.1, 5.9.2 and 5.9.5, with the values pinned in the ROSS test suite (see each
// JSON file's "source"). Our 6-element mesh is the book's, so agreement is limited only by the
// printed digits: the published tolerance (rtol 1e-3; 1e-2 for the damped example) is used.
#include <gtest/gtest.h>

#include <algorithm>
#include <numbers>

#include "rubdyn/analysis/modal_analysis.hpp"
#include "rubdyn/core/units.hpp"
#include "support/reference_case.hpp"

namespace rubdyn {
namespace {

std::vector<double> natural_frequencies(const ModalResult& r, Index n) {
  std::vector<double> w;
  for (const Mode& m : r.modes) {
    if (m.rigid_body) continue;  // the free torsional and axial rigid-body motions
    w.push_back(m.natural_frequency);
    if (static_cast<Index>(w.size()) == n) break;
  }
  return w;
}

void expect_close(const std::vector<double>& got, const nlohmann::json& expected, double rtol,
                  double scale = 1.0) {
  ASSERT_GE(got.size(), expected.size());
  for (std::size_t i = 0; i < expected.size(); ++i) {
    const double want = expected[i].get<double>() * scale;
    EXPECT_NEAR(got[i], want, rtol * want) << "mode " << i;
  }
}

ModalSolver solver_for(const nlohmann::json& ref) {
  ModalOptions options;
  options.count = 12;
  return ModalSolver(build_linear_system(test::friswell_rotor(ref)), options);
}

TEST(FriswellExample591, IsotropicBearingsAtRestAndAt4000rpm) {
  const auto ref = test::load_reference_case("friswell_5_9_1_isotropic.json");
  const ModalSolver solver = solver_for(ref);
  const auto& e = ref.at("expected");
  expect_close(natural_frequencies(solver.solve(0.0), 6), e["speed_0_rpm"]["wn_rad_s_6dof"], 1e-3);
  expect_close(natural_frequencies(solver.solve(rpm_to_rad_s(4000)), 6),
               e["speed_4000_rpm"]["wn_rad_s_6dof"], 1e-3);
}

TEST(FriswellExample591, WhirlDirectionsAt4000rpm) {
  const auto ref = test::load_reference_case("friswell_5_9_1_isotropic.json");
  const ModalResult r = solver_for(ref).solve(rpm_to_rad_s(4000));
  std::vector<Whirl> lateral;
  for (const Mode& m : r.modes)
    if (!m.rigid_body && m.kind == ModeKind::Lateral) lateral.push_back(m.whirl);
  // Published labels: 1B, 1F, 2B, 2F, 3B.
  const std::vector<Whirl> want = {Whirl::Backward, Whirl::Forward, Whirl::Backward, Whirl::Forward,
                                   Whirl::Backward};
  ASSERT_GE(lateral.size(), want.size());
  for (std::size_t i = 0; i < want.size(); ++i) EXPECT_EQ(lateral[i], want[i]) << "mode " << i;
}

TEST(FriswellExample591, TorsionalModeIsFoundAndLabelled) {
  const auto ref = test::load_reference_case("friswell_5_9_1_isotropic.json");
  const ModalResult r = solver_for(ref).solve(0.0);
  const auto torsion = std::find_if(r.modes.begin(), r.modes.end(), [](const Mode& m) {
    return m.kind == ModeKind::Torsional && !m.rigid_body;
  });
  ASSERT_NE(torsion, r.modes.end());
  EXPECT_NEAR(torsion->natural_frequency, 650.41, 1e-3 * 650.41);
  // The bearings restrain neither torsion nor axial motion: both rigid-body modes are reported.
  const auto rigid =
      std::count_if(r.modes.begin(), r.modes.end(), [](const Mode& m) { return m.rigid_body; });
  EXPECT_GE(rigid, 2);
}

TEST(FriswellExample592, AnisotropicBearingsAtRestAndAt4000rpm) {
  const auto ref = test::load_reference_case("friswell_5_9_2_anisotropic.json");
  const ModalSolver solver = solver_for(ref);
  const auto& e = ref.at("expected");
  expect_close(natural_frequencies(solver.solve(0.0), 6), e["test_examples_0rpm_wn_rad_s"], 1e-3);
  expect_close(natural_frequencies(solver.solve(rpm_to_rad_s(4000)), 6),
               e["test_examples_4000rpm_wn_rad_s"], 1e-3);
}

TEST(FriswellExample592, CampbellValuesMatchRossRegressionOnTheSameMesh) {
  // ROSS's own 6-element regression is pinned to 1e-7; the two codes share the discretisation but
  // not the arithmetic, so 1e-6 relative is asked here (well below the book's 4 digits).
  const auto ref = test::load_reference_case("friswell_5_9_2_anisotropic.json");
  const ModalSolver solver = solver_for(ref);
  const auto& c = ref["expected"]["campbell_6_elements_wd_rad_s"];
  for (std::size_t k = 0; k < c["speeds_rad_s"].size(); ++k) {
    const ModalResult r = solver.solve(c["speeds_rad_s"][k].get<double>());
    std::vector<double> wd;
    for (const Mode& m : r.modes)
      if (!m.rigid_body) wd.push_back(m.damped_frequency);
    std::vector<double> want;
    for (const auto& v : c["wd"][k]) want.push_back(v.get<double>());
    std::sort(want.begin(), want.end());
    ASSERT_GE(wd.size(), want.size());
    for (std::size_t i = 0; i < want.size(); ++i)
      EXPECT_NEAR(wd[i], want[i], 1e-6 * want[i]) << "speed " << k << " mode " << i;
  }
}

TEST(FriswellExample595, DampedBearingsNaturalAndDampedFrequencies) {
  const auto ref = test::load_reference_case("friswell_5_9_5_damped.json");
  const ModalSolver solver = solver_for(ref);
  const auto& e = ref.at("expected");
  const double hz = 2 * std::numbers::pi;
  for (const auto& [key, speed] : {std::pair{"speed_0_rpm", 0.0}, {"speed_4000_rpm", 4000.0}}) {
    const ModalResult r = solver.solve(rpm_to_rad_s(speed));
    std::vector<const Mode*> modes;
    for (const Mode& m : r.modes)
      if (!m.rigid_body && !m.overdamped) modes.push_back(&m);
    // Published lists are sorted by wd, with the torsional mode in place (see the JSON notes).
    std::sort(modes.begin(), modes.end(), [](const Mode* a, const Mode* b) {
      return a->damped_frequency < b->damped_frequency;
    });
    const auto& wn = e[key]["wn_Hz"];
    const auto& wd = e[key]["wd_Hz"];
    std::vector<double> got_wn, got_wd;
    for (const Mode* m : modes) {
      got_wn.push_back(m->natural_frequency);
      got_wd.push_back(m->damped_frequency);
    }
    SCOPED_TRACE(key);
    expect_close(got_wd, wd, 1e-2, hz);
    expect_close(got_wn, wn, 1e-2, hz);
  }
}

}  // namespace
}  // namespace rubdyn
