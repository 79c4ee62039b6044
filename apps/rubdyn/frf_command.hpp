// `rubdyn frf`: the steady response to harmonic forces of fixed direction (a shaker; with a unit
// force, receptances) over a list of excitation frequencies, the rotor spinning at one speed
// (analysis/unbalance_response.hpp, frequency_response), with a CSV table and a Bode picture.
#pragma once

#include "screen.hpp"

#include <optional>
#include <string>
#include <vector>

namespace rubdyn::cli {

struct FrfArgs {
  ScreenOptions screen;
  std::string model;
  std::optional<std::string> units;  ///< a NASTRAN deck's unit system
  std::vector<std::string> forces;   ///< "NODE,DOF[,AMPLITUDE[,PHASE_DEG]]", at least one
  std::string hz, rad_s;             ///< excitation frequencies (speed_list.hpp); exactly one
  std::optional<double> spin_rpm, spin_rad_s;  ///< Ω; default at rest
  std::vector<std::string> responses;          ///< "NODE,DOF"; empty = the forced DOFs
  std::string output;                          ///< output folder; empty = MODEL-frf
};

/// Prints each response's peak and writes frf.csv and frf.png/.svg. Bad arguments and unknown
/// nodes throw std::invalid_argument.
int run_frf(const FrfArgs& args);

}  // namespace rubdyn::cli
