// `rubdyn stability SWEEP`: the stability map of the steady rub over a sweep's grid — growth
// rate of the linearised rubbing rotor per case and the onset along the first parameter for each
// value of the others (study/stability_map.hpp). Outputs: docs/input.md §7.8 (the maps: §5).
#pragma once

#include "screen.hpp"

#include <string>

namespace rubdyn::cli {

struct StabilityArgs {
  std::string sweep;
  std::string output;  ///< default: SWEEP-stem + "-stability"
  int jobs = 0;        ///< curves at once; 0: every core
  ScreenOptions screen;
};

int run_stability(const StabilityArgs& args);

}  // namespace rubdyn::cli
