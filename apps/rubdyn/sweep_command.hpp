// `rubdyn sweep SWEEP`: runs every case of a parameter sweep on worker threads (-j) and, under
// mpirun, across MPI ranks; records each finished case in a journal at once, so a killed sweep
// restarted with the same command runs only the cases that are missing. Outputs: docs/input.md
// §7.7 (the command: §6.8).
#pragma once

#include "screen.hpp"

#include <string>

namespace rubdyn::cli {

struct SweepArgs {
  std::string sweep;
  std::string output;  ///< default: SWEEP-stem + "-sweep"
  int jobs = 0;        ///< worker threads per process; 0: every core (1 per rank under mpirun)
  ScreenOptions screen;
  bool restart = false;  ///< discard the results already in the output folder
  bool force = false;    ///< run even if the cases at once would not fit in memory or on disk
};

int run_sweep(const SweepArgs& args);
/// `rubdyn check SWEEP`: reads the sweep and builds every case's study, and says what it would run.
int check_sweep(const std::string& path, bool quiet);

}  // namespace rubdyn::cli
