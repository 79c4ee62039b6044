// `rubdyn validate`: runs the paper's claims and the published verification cases (all, the fast
// subset CI runs, or the ones named) and writes DIR/report.md with the pictures in
// DIR/figures/. Exit code 0 if every check passes, 5 if one fails (docs/input.md §6.10).
#pragma once

#include "screen.hpp"

#include <string>
#include <vector>

namespace rubdyn::cli {

struct ValidateArgs {
  ScreenOptions screen;
  std::string output = "validation-report";
  std::string root = ".";  ///< the source tree: examples/ and tests/data/reference_cases/
  bool fast = false;
  std::vector<std::string> only;  ///< claim ids or group names; empty: all
  int jobs = 1;                   ///< claim groups run at once
};

int run_validate(const ValidateArgs& args);

}  // namespace rubdyn::cli
