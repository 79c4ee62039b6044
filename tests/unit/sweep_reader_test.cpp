// Sweep files: the cases a sweep defines (grid, zip, ranges, Monte Carlo) and the errors of bad
// sweeps, each at its file, line and key, before any case runs.
#include <gtest/gtest.h>
#include <unistd.h>

#include <cmath>
#include <filesystem>
#include <fstream>
#include <functional>

#include "rubdyn/core/error.hpp"
#include "rubdyn/io/sweep_reader.hpp"
#include "rubdyn/io/sweep_studies.hpp"
#include "support/test_models.hpp"

namespace rubdyn {
namespace {

namespace fs = std::filesystem;

std::string message_of(const std::function<void()>& f) {
  try {
    f();
  } catch (const std::exception& e) {
    return e.what();
  }
  return "";
}

SweepDefinition sweep(const std::string& text) {
  return read_sweep_string("study = \"base.toml\"\n" + text, "sweep.toml");
}

TEST(SweepReader, AGridHasEveryCombinationWithTheLastParameterFastest) {
  const SweepDefinition s = sweep(R"(
[[parameter]]
path = "interaction.stiffness"
values = [1e5, 1e6]
[[parameter]]
path = "speed.rpm"
values = [3000, 6000, 9000]
)");
  EXPECT_EQ(s.design, SweepDefinition::Design::Grid);
  ASSERT_EQ(s.cases.size(), 6u);
  EXPECT_EQ(s.cases[0], (std::vector<double>{1e5, 3000}));
  EXPECT_EQ(s.cases[2], (std::vector<double>{1e5, 9000}));
  EXPECT_EQ(s.cases[3], (std::vector<double>{1e6, 3000}));
  EXPECT_EQ(s.study_path, "base.toml");
}

TEST(SweepReader, ZippedListsGiveOneCasePerPositionAndMustHaveOneLength) {
  const SweepDefinition s = sweep(R"(combine = "zip"
[[parameter]]
path = "a.x"
values = [1, 2, 3]
[[parameter]]
path = "a.y"
range = {from = 10, to = 30, count = 3}
)");
  ASSERT_EQ(s.cases.size(), 3u);
  EXPECT_EQ(s.cases[1], (std::vector<double>{2, 20}));
  const std::string m = message_of([] {
    sweep(
        "combine = \"zip\"\n[[parameter]]\npath = \"a.x\"\nvalues = [1, 2]\n"
        "[[parameter]]\npath = \"a.y\"\nvalues = [1, 2, 3]\n");
  });
  EXPECT_NE(m.find("sweep.toml:8:10: 'parameter[2].values': combine = \"zip\" needs lists of "
                   "one length"),
            std::string::npos)
      << m;
}

TEST(SweepReader, ALogRangeHitsEveryDecadeExactly) {
  const SweepDefinition s = sweep(R"(
[[parameter]]
path = "interaction.plowing.coefficient"
range = {from = 1e-6, to = 1e-2, count = 5, spacing = "log"}
)");
  ASSERT_EQ(s.cases.size(), 5u);
  // The values are rounded to 15 significant digits, so the decades come out exact.
  for (int i = 0; i < 5; ++i)
    EXPECT_EQ(s.cases[static_cast<std::size_t>(i)][0], std::pow(10.0, i - 6));
  EXPECT_NE(message_of([] {
              sweep(
                  "[[parameter]]\npath = \"a.b\"\nrange = {from = 0, to = 1, count = 3, "
                  "spacing = \"log\"}\n");
            }).find("spacing = \"log\" needs from > 0 and to > 0"),
            std::string::npos);
}

TEST(SweepReader, RangesWithSubnormalOrExtremeEndsAreRead) {
  // Subnormal ends used to fail as "stod" (no file, line or key); ends near ±DBL_MAX made the
  // middle values infinite.
  const SweepDefinition tiny = sweep(R"(
[[parameter]]
path = "a.b"
range = {from = 1e-310, to = 3e-310, count = 3}
)");
  ASSERT_EQ(tiny.cases.size(), 3u);
  EXPECT_EQ(tiny.cases[0][0], 1e-310);
  EXPECT_NEAR(tiny.cases[1][0], 2e-310, 1e-320);
  const SweepDefinition log = sweep(R"(
[[parameter]]
path = "a.b"
range = {from = 1e-320, to = 1e-300, count = 3, spacing = "log"}
)");
  EXPECT_NEAR(log.cases[1][0] / 1e-310, 1.0, 1e-3);
  const SweepDefinition huge = sweep(R"(
[[parameter]]
path = "a.b"
range = {from = -1.7e308, to = 1.7e308, count = 3}
)");
  EXPECT_EQ(huge.cases[1][0], 0.0);
  EXPECT_TRUE(std::isfinite(huge.cases[2][0]));
}

TEST(SweepReader, MonteCarloDrawsDependOnlyOnTheSeed) {
  const std::string text = R"(
[monte_carlo]
samples = 2000
seed = SEED
[[parameter]]
path = "damping.g"
distribution = {kind = "uniform", min = 0.01, max = 0.05}
[[parameter]]
path = "speed.rpm"
distribution = {kind = "normal", mean = 6000, std = 100}
[[parameter]]
path = "interaction.stiffness"
distribution = {kind = "lognormal", median = 5e5, sigma = 0.2}
)";
  auto with_seed = [&](const char* seed) {
    std::string t = text;
    t.replace(t.find("SEED"), 4, seed);
    return sweep(t);
  };
  const SweepDefinition a = with_seed("7"), b = with_seed("7"), c = with_seed("8");
  EXPECT_EQ(a.cases, b.cases);  // bit for bit
  EXPECT_NE(a.cases, c.cases);
  // Sample statistics of 2000 draws: the tolerances are about 4 standard errors.
  double sum_u = 0, sum_n = 0, sum_n2 = 0, sum_log = 0;
  for (const auto& row : a.cases) {
    EXPECT_GE(row[0], 0.01);
    EXPECT_LT(row[0], 0.05);
    sum_u += row[0];
    sum_n += row[1];
    sum_n2 += row[1] * row[1];
    sum_log += std::log(row[2]);
  }
  const double n = 2000;
  EXPECT_NEAR(sum_u / n, 0.03, 4 * 0.04 / std::sqrt(12 * n));
  EXPECT_NEAR(sum_n / n, 6000, 4 * 100 / std::sqrt(n));
  EXPECT_NEAR(std::sqrt(sum_n2 / n - (sum_n / n) * (sum_n / n)), 100, 4 * 100 / std::sqrt(2 * n));
  EXPECT_NEAR(std::exp(sum_log / n), 5e5, 5e5 * 4 * 0.2 / std::sqrt(n));
}

TEST(SweepReader, AMonteCarloDrawOutsideItsBoundsIsAnErrorAtTheParameter) {
  const std::string m = message_of([] {
    sweep(R"(
[monte_carlo]
samples = 100
seed = 1
[[parameter]]
path = "speed.rpm"
distribution = {kind = "normal", mean = 6000, std = 1000}
min = 5000
)");
  });
  EXPECT_NE(m.find("sweep.toml:7:8: 'parameter[1]': case"), std::string::npos) << m;
  EXPECT_NE(m.find("is outside its bounds [5000, inf] (drawn;"), std::string::npos) << m;
}

TEST(SweepReader, UnknownKeysAndBadEntriesAreErrorsWithTheirLine) {
  EXPECT_NE(message_of([] {
              sweep("[[parameter]]\npath = \"a.b\"\nvalues = [1]\nvalue = 2\n");
            }).find("sweep.toml:5:1: 'parameter[1].value': unknown key"),
            std::string::npos);
  EXPECT_NE(message_of([] {
              sweep("[[parameter]]\npath = \"a..b\"\nvalues = [1]\n");
            }).find("sweep.toml:3:8: 'parameter[1].path': \"a..b\" is not a key path"),
            std::string::npos);
  EXPECT_NE(message_of([] {
              sweep("[[parameter]]\npath = \"a.b\"\n");
            }).find("give 'values' (a list) or 'range' (a table), exactly one"),
            std::string::npos);
  EXPECT_NE(message_of([] {
              sweep("combine = \"full\"\n[[parameter]]\npath = \"a\"\nvalues = [1]\n");
            }).find("'combine': expected one of \"grid\", \"zip\""),
            std::string::npos);
  EXPECT_NE(message_of([] {
              sweep(
                  "[[parameter]]\npath = \"a\"\nvalues = [1]\n[output]\n"
                  "keep_histories = [1]\n");
            }).find("case 1 does not exist (cases 0 to 0)"),
            std::string::npos);
  EXPECT_NE(message_of([] {
              sweep(
                  "[[parameter]]\npath = \"a\"\nvalues = [1]\n[[plot]]\nx = \"a\"\n"
                  "y = \"max_displacement\"\n");
            }).find("'plot[1].y': \"max_displacement\" is not a metric"),
            std::string::npos);
  EXPECT_NE(message_of([] {
              sweep(
                  "[[parameter]]\npath = \"a\"\nvalues = [0, 1]\n[[plot]]\n"
                  "x = \"a\"\ny = \"rub_work\"\nlog_x = true\n");
            }).find("a log axis needs values > 0"),
            std::string::npos);
}

// A base study on disk (one disk on springs, a radial gap) for the case studies.
class SweepStudies : public ::testing::Test {
 protected:
  void SetUp() override {
    // One folder per test and process: CTest runs the tests of this fixture in parallel.
    dir = fs::temp_directory_path() /
          ("rubdyn-sweep-studies-" + std::to_string(::getpid()) + "-" +
           ::testing::UnitTest::GetInstance()->current_test_info()->name());
    fs::create_directories(dir);
    std::ofstream(dir / "base.toml") << "title = \"base\"\n"
                                     << test::disk_on_springs_model_table() << R"([damping]
model = "none"
[speed]
profile = "constant"
rpm = 3000
[[interaction]]
type = "radial_gap"
node = 1
clearance = 0.001
stiffness = 1e7
[transient]
duration = 0.01
time_step = 1e-4
)";
  }
  void TearDown() override { fs::remove_all(dir); }
  SweepDefinition read(const std::string& parameters) {
    return read_sweep_string("study = \"base.toml\"\n" + parameters, (dir / "sweep.toml").string());
  }
  fs::path dir;
};

TEST_F(SweepStudies, EveryCaseGetsItsValues) {
  const SweepDefinition s = read(
      "[[parameter]]\npath = \"interaction.stiffness\"\nvalues = [1e6, 2e6]\n"
      "[[parameter]]\npath = \"speed.rpm\"\nvalues = [1000, 2000]\n");
  const std::vector<Study> studies = sweep_case_studies(s, read_sweep_inputs(s));
  ASSERT_EQ(studies.size(), 4u);
  EXPECT_DOUBLE_EQ(studies[3].speed.speed(0), 2000 * 3.14159265358979323846 / 30);
  EXPECT_DOUBLE_EQ(studies[1].speed.speed(0), 2000 * 3.14159265358979323846 / 30);
  EXPECT_DOUBLE_EQ(studies[0].speed.speed(0), 1000 * 3.14159265358979323846 / 30);
}

TEST_F(SweepStudies, ABadPathIsReportedAtTheParameterWithTheCaseAndValue) {
  const SweepDefinition s = read(
      "[[parameter]]\npath = \"speed.rpm\"\nvalues = [1000, 2000]\n"
      "[[parameter]]\npath = \"damping.gg\"\nvalues = [0.02]\n");
  const std::string m = message_of([&] { sweep_case_studies(s, read_sweep_inputs(s)); });
  EXPECT_NE(m.find("sweep.toml:6:8: parameter \"damping.gg\" (case 0, value 0.02): "),
            std::string::npos)
      << m;
  EXPECT_NE(m.find("'damping.gg': unknown key"), std::string::npos) << m;
}

TEST_F(SweepStudies, AnOutOfRangeValueIsReportedBeforeAnyCaseRuns) {
  const SweepDefinition s =
      read("[[parameter]]\npath = \"interaction[1].clearance\"\nvalues = [0.001, -0.002]\n");
  const std::string m = message_of([&] { sweep_case_studies(s, read_sweep_inputs(s)); });
  EXPECT_NE(m.find("sweep.toml:3:8: parameter \"interaction[1].clearance\" (case 1, value "
                   "-0.002): "),
            std::string::npos)
      << m;
  EXPECT_NE(m.find("expected a number >= 0"), std::string::npos) << m;
}

TEST_F(SweepStudies, AMissingTableIsReportedAtTheParameter) {
  const SweepDefinition s = read("[[parameter]]\npath = \"gravity.x\"\nvalues = [1]\n");
  const std::string m = message_of([&] { sweep_case_studies(s, read_sweep_inputs(s)); });
  EXPECT_NE(m.find("sweep.toml:3:8: parameter \"gravity.x\" (case 0, value 1): \"gravity.x\": "
                   "the study has no 'gravity'"),
            std::string::npos)
      << m;
}

}  // namespace
}  // namespace rubdyn
