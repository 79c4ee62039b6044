// The size of a transient run, estimated before it starts, so that a run too large for the
// machine is refused at once instead of failing (or swapping) hours later.
#pragma once

#include "rubdyn/study/study.hpp"

namespace rubdyn {

struct RunSizeEstimate {
  double recorded_times = 0;   ///< nominal: duration / step / every, plus the start
  double values_per_time = 0;  ///< time, speed, angle, probes, supports, interactions, all DOFs
  /// Memory for the recorded histories while the run is written: the histories, the row-major
  /// copy and the in-memory HDF5 file that write them (3 × 8 bytes per value).
  double history_bytes = 0;
};

/// Throws ModelError if the study has no model.
RunSizeEstimate estimate_run_size(const Study& study);

}  // namespace rubdyn
