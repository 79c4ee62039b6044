// `rubdyn validate --fast`, end to end: the subset CI runs writes a report listing each fast
// claim with a status, and every picture it references exists.
#include <gtest/gtest.h>
#include <unistd.h>

#include <filesystem>
#include <fstream>
#include <regex>
#include <sstream>

#include "run_cli.hpp"

namespace {

namespace fs = std::filesystem;

const char* const kFastClaims[] = {"fig4-first-critical-near-3000",
                                   "fig5-orbit-vs-speed",
                                   "fig6-largest-at-8000",
                                   "fig6-within-casing",
                                   "fig10-sixteen-blades-continuous",
                                   "discrete-rings-limit-law",
                                   "fig13-exponential-growth",
                                   "fig15-moment-small-and-opposed",
                                   "fig15-always-opposed",
                                   "friswell-5.9.1",
                                   "friswell-5.9.2",
                                   "friswell-5.9.5",
                                   "annular-rub-transient",
                                   "annular-rub-stability",
                                   "backward-whirl-threshold"};

std::string validate_arguments(const fs::path& dir) {
  return std::string("validate --fast -j 2 --root ") + RUBDYN_SOURCE_DIR + " -o " + dir.string();
}

TEST(ValidateCommand, FastSubsetWritesTheReportWithItsPictures) {
  const fs::path dir =
      fs::temp_directory_path() / ("rubdyn-validate-fast-" + std::to_string(::getpid()));
  fs::remove_all(dir);
  const auto r = rubdyn::test::run_rubdyn(validate_arguments(dir));
  ASSERT_EQ(r.status, 0) << r.output;
  std::ifstream in(dir / "report.md");
  std::stringstream text;
  text << in.rdbuf();
  const std::string report = text.str();
  for (const char* id : kFastClaims) {
    // In the summary table: `id` | numbers | reference | status |.
    const std::regex row("\\| `" + std::string(id) +
                         "` \\|[^\\n]*\\| (reproduced|not reproduced) \\|");
    EXPECT_TRUE(std::regex_search(report, row)) << id;
    EXPECT_NE(r.output.find(id), std::string::npos) << id;
  }
  EXPECT_EQ(report.find("fig3-rings-follow-gap"), std::string::npos) << "a slow claim ran";
  const std::regex image("!\\[\\]\\(([^)]+)\\)");
  int pictures = 0;
  for (auto it = std::sregex_iterator(report.begin(), report.end(), image);
       it != std::sregex_iterator(); ++it, ++pictures)
    EXPECT_TRUE(fs::is_regular_file(dir / (*it)[1].str())) << (*it)[1].str();
  EXPECT_GT(pictures, 10);
  for (const auto& f : fs::recursive_directory_iterator(dir)) {
    if (!f.is_regular_file()) continue;  // pictures only: no SVG, CSV or HDF5 beside the report
    EXPECT_TRUE(f.path().extension() == ".png" || f.path().filename() == "report.md") << f.path();
  }
  fs::remove_all(dir);
}

TEST(ValidateCommand, UnknownClaimIsAUsageError) {
  const auto r = rubdyn::test::run_rubdyn(
      std::string("validate --root ") + RUBDYN_SOURCE_DIR + " --only no-such-claim -o " +
      (fs::temp_directory_path() / ("rubdyn-validate-bad-" + std::to_string(::getpid()))).string());
  EXPECT_EQ(r.status, 2) << r.output;
  EXPECT_NE(r.output.find("no-such-claim"), std::string::npos) << r.output;
}

}  // namespace
