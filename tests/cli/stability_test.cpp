// End-to-end tests of `rubdyn stability`: the stability map of the steady rub over a sweep grid.
#include <gtest/gtest.h>
#include <unistd.h>

#include <filesystem>
#include <fstream>
#include <sstream>
#include <string>
#include <vector>

#include "run_cli.hpp"

namespace rubdyn::test {
namespace {

namespace fs = std::filesystem;

std::vector<std::string> lines_of(const fs::path& file) {
  std::ifstream in(file);
  std::vector<std::string> lines;
  for (std::string line; std::getline(in, line);) lines.push_back(line);
  return lines;
}

TEST(StabilityCommand, MapsTheFig12And13SweepWithOnsetsPerDamping) {
  // The committed Figs. 12-13 sweep (D × damping at 9000 rpm): one onset per damping, the same
  // values as the validation test's bisection (tests/validation/paper_plowing_onset_test.cpp:
  // 2.17e-5, 5.98e-5, 9.80e-5), to the 12-halving bisection's 1e-3.
  const fs::path dir =
      fs::temp_directory_path() / ("rubdyn_stability_fig12_" + std::to_string(::getpid()));
  fs::remove_all(dir);
  const Outcome r = run_rubdyn(std::string("stability ") + RUBDYN_EXAMPLES_DIR +
                               "/paper/fig12_13_sweep.toml -o " + dir.string());
  ASSERT_EQ(r.status, 0) << r.output;
  EXPECT_NE(r.output.find("damping.g = 0.03: unstable from interaction.plowing.coefficient = "
                          "5.97"),
            std::string::npos)
      << r.output;
  const auto points = lines_of(dir / "stability.csv");
  ASSERT_EQ(points.size(), 61u);  // header + 20 values of D × 3 dampings
  EXPECT_EQ(points.front().rfind("case,interaction.plowing.coefficient,damping.g,status,", 0), 0u);
  const auto onsets = lines_of(dir / "onset.csv");
  ASSERT_EQ(onsets.size(), 4u);
  const double expected[] = {2.166e-5, 5.977e-5, 9.797e-5};
  for (int k = 0; k < 3; ++k) {
    std::stringstream row(onsets[static_cast<std::size_t>(k + 1)]);
    std::string damping, onset;
    std::getline(row, damping, ',');
    std::getline(row, onset, ',');
    EXPECT_NEAR(std::stod(onset), expected[k], 1e-3 * expected[k]) << onsets[k + 1];
  }
  EXPECT_TRUE(fs::exists(dir / "growth_rate.png"));
  EXPECT_TRUE(fs::exists(dir / "summary.json"));
}

TEST(StabilityCommand, RefusesMonteCarloSweeps) {
  const fs::path dir =
      fs::temp_directory_path() / ("rubdyn_stability_mc_" + std::to_string(::getpid()));
  fs::create_directories(dir);
  std::ofstream(dir / "mc.toml")
      << "study = \"" << RUBDYN_EXAMPLES_DIR
      << "/paper/fig11_plowing_base.toml\"\n"
         "[monte_carlo]\nsamples = 3\nseed = 1\n"
         "[[parameter]]\npath = \"damping.g\"\n"
         "distribution = { kind = \"uniform\", min = 0.01, max = 0.05 }\n";
  const Outcome r =
      run_rubdyn("stability " + (dir / "mc.toml").string() + " -q -o " + (dir / "out").string());
  EXPECT_EQ(r.status, 1) << r.output;
  EXPECT_NE(r.output.find("needs a grid or zipped values"), std::string::npos) << r.output;
}

}  // namespace
}  // namespace rubdyn::test
