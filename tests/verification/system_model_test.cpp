// The rotor inside its structure (examples/engine_system/engine.toml): the fan's rub on a casing
// node of the flexible structure, with the contact loads flowing into the casing and mounts.
// The energy budget (vibration, strain, spin) must close with the casing's motion in it, and
// every force the contact puts on the rotor must come back on the casing.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <filesystem>
#include <fstream>
#include <iterator>
#include <string>

#include <unistd.h>

#include "rubdyn/io/study_reader.hpp"
#include "rubdyn/study/run.hpp"

namespace rubdyn {
namespace {

const std::string kModel = std::string(RUBDYN_EXAMPLES_DIR) + "/engine_system/engine.toml";

// The largest |residual| of a free spin's energy budget, and the largest radial excursion
// √(ux² + uy²) of a probe's history.
double worst_residual(const TransientResult& r) {
  double worst = 0;
  for (const EnergyBudgetRow& row : r.spin->energy) worst = std::max(worst, std::abs(row.residual));
  return worst;
}
double radial_peak(const Matrix& history) {
  double peak = 0;
  for (Index i = 0; i < history.rows(); ++i)
    peak = std::max(peak, std::hypot(history(i, 0), history(i, 1)));
  return peak;
}

// The example's blade-out as a free spin (so that the budget is kept), 0.05 s: the fan rubs the
// casing's centre node from the first milliseconds.
std::string free_spin_study() {
  return R"(title = "engine system, free spin"
[model]
file = ")" +
         kModel + R"("
[damping]
model = "structural"
g = 0.02
[speed]
profile = "free"
rpm = 6000.0
[speed.torque]
drag = [200.0, 0.0, 0.0]
[[unbalance]]
node = 1
amount = 0.2
[[interaction]]
type = "radial_gap"
name = "fan_rub"
node = 1
case_node = 100
clearance = 0.1
stiffness = 5.0e5
friction = 0.005
radius = 10.0
[transient]
duration = 0.05
time_step = 2.0e-5
scheme = "newmark"
[output]
probes = [1, 100]
)";
}

TEST(SystemModel, TheEnergyBudgetClosesWithTheCasingMoving) {
  const Study study = read_study_string(free_spin_study(), "engine_free.toml");
  const TransientResult r = run(study);
  ASSERT_EQ(r.status, TransientResult::Status::Completed) << r.message;
  ASSERT_TRUE(r.spin.has_value());
  const double scale = r.spin->energy.front().spin_kinetic;
  const double worst = worst_residual(r);
  // Average acceleration conserves energy to round-off and the Newton tolerance; with the rub's
  // work on the casing's DOFs left out the residual would be of the order of the rub work
  // (1e-2 of the spin energy). Measured 2.6e-11 over 0.1 s; 1e-9 allowed.
  EXPECT_LT(worst, 1e-9 * scale);
  EXPECT_LT(r.spin->energy.back().interactions, 0.0);  // the rub took energy out
  // The casing moves: the contact's loads reached it.
  EXPECT_GT(radial_peak(r.probe_displacement.at(1)), 0.01);
}

// The simplest flexible casing: one node, a point mass on springs to ground, its rotations held.
// The reference rotor's fan (free in torsion, for the free spin) rubs it. Every force of the
// contact comes back on the casing, so the casing obeys m ẍ + k x = −f (its own equation, with f
// the rub force on the rotor) and the energy budget, casing included, closes.
TEST(SystemModel, ACasingNodeMayBeAPointMassOnSprings) {
  const std::filesystem::path dir = std::filesystem::temp_directory_path() /
                                    ("rubdyn-point-casing-" + std::to_string(::getpid()));
  std::filesystem::create_directories(dir);
  std::string rotor;
  {
    std::ifstream in(std::string(RUBDYN_EXAMPLES_DIR) + "/reference_rotor/rotor_free_torsion.toml");
    rotor.assign(std::istreambuf_iterator<char>(in), {});
  }
  std::ofstream(dir / "model.toml")
      << rotor
      << "\n[[node]]\nid = 100\nz = 40.0\n[[point_mass]]\nnode = 100\nmass = 0.2\n"
         "[[support]]\nname = \"casing_mount\"\nnode = 100\nkxx = 2.0e5\nkyy = 2.0e5\n"
         "[[fixed]]\nnodes = [100]\ndofs = [\"uz\", \"rx\", \"ry\", \"rz\"]\n";
  const std::string study =
      "title = \"point-mass casing\"\n[model]\nfile = \"" + (dir / "model.toml").string() + R"("
[damping]
model = "none"
[speed]
profile = "free"
rpm = 6000.0
[[unbalance]]
node = 1
amount = 0.2
[[interaction]]
type = "radial_gap"
name = "rub"
node = 1
case_node = 100
clearance = 0.05
stiffness = 5.0e5
friction = 0.1
radius = 10.0
[transient]
duration = 0.05
time_step = 1.0e-5
scheme = "newmark"
[output]
probes = [1, 100]
)";
  const TransientResult r = run(read_study_string(study, "point_casing.toml"));
  std::filesystem::remove_all(dir);
  ASSERT_EQ(r.status, TransientResult::Status::Completed) << r.message;
  ASSERT_TRUE(r.spin.has_value());
  // As above: average acceleration keeps the budget to round-off and the Newton tolerance.
  EXPECT_LT(worst_residual(r), 1e-9 * r.spin->energy.front().spin_kinetic);
  // The casing moved, pushed by the rub: its largest excursion is a good part of the clearance.
  const Matrix& casing = r.probe_displacement.at(1);
  const double peak = radial_peak(casing);
  EXPECT_GT(peak, 1e-3);
  // Its mount carries k x: the support load on it is the spring force of its motion (2e5 x).
  const auto mount =
      std::find_if(r.supports.begin(), r.supports.end(),
                   [](const SupportLoadHistory& h) { return h.name == "casing_mount"; });
  ASSERT_NE(mount, r.supports.end());
  // The support load is K_e q of the same recorded displacement: equal up to round-off, 1e-9.
  for (Index i = 0; i < casing.rows(); i += 50)
    EXPECT_NEAR(mount->load(i, 0), 2.0e5 * casing(i, 0), 1e-9 * 2.0e5 * peak) << i;
}

}  // namespace
}  // namespace rubdyn
