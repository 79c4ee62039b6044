// `rubdyn run STUDY`: a transient blade-out run with a progress display; Ctrl-C stops it cleanly
// and what was computed is written.
#pragma once

#include "screen.hpp"

#include <optional>
#include <string>

namespace rubdyn::cli {

struct RunArgs {
  std::string study;                 ///< a study file (TOML) or a NASTRAN transient deck
  std::optional<std::string> units;  ///< a deck's unit system (--units)
  std::string output;                ///< default: STUDY-stem next to the working directory
  ScreenOptions screen;
  bool force = false;  ///< run even if the histories would not fit in the machine's memory
};

int run_study(const RunArgs& args);
/// `rubdyn check STUDY`: validates a study file and prints what it would run.
int check_study(const std::string& path, bool quiet);

}  // namespace rubdyn::cli
