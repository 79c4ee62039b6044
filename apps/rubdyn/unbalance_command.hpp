// `rubdyn unbalance`: steady-state synchronous unbalance response over a list of speeds
// (analysis/unbalance_response.hpp), with a CSV table, a Bode and a polar picture.
#pragma once

#include "screen.hpp"

#include <optional>
#include <string>
#include <vector>

namespace rubdyn::cli {

struct UnbalanceArgs {
  ScreenOptions screen;
  std::string model;
  std::optional<std::string> units;     ///< a NASTRAN deck's unit system
  std::string rpm, rad_s;               ///< speed lists (see speed_list.hpp); exactly one is given
  std::vector<std::string> unbalances;  ///< "NODE,AMOUNT,PHASE_DEG", at least one; AMOUNT = U in
                                        ///< the model's mass·length unit (lbf·s² or kg·m)
  std::vector<int> probes;              ///< node ids to report; empty = the unbalance nodes
  std::string critical_rpm;             ///< optional list of critical speeds (rpm) to mark
  std::string output;                   ///< output folder; empty = MODEL-unbalance
};

/// Prints the peak orbit per probe and writes unbalance.csv, unbalance_bode.png/.svg and
/// unbalance_polar.png/.svg (the polar picture is of the first probe). Bad arguments and unknown
/// nodes throw std::invalid_argument.
int run_unbalance(const UnbalanceArgs& args);

}  // namespace rubdyn::cli
