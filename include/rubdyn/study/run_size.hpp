// The size of a transient run, estimated before it starts (from the study alone, nothing
// assembled), so that a run too large for the machine is refused at once instead of failing (or
// swapping) hours later.
#pragma once

#include "rubdyn/study/study.hpp"

namespace rubdyn {

struct RunSizeEstimate {
  double recorded_times = 0;  ///< nominal: duration / step / every, plus the start
  double values_per_time =
      0;  ///< held in memory: time, speed, angle, probes, supports, interactions
  double all_dofs_per_time = 0;  ///< with [output] all_dofs: the model's DOFs
  /// Bytes for the histories held in memory while the run is written: the histories, their
  /// matrices and the in-memory HDF5 file (3 × 8 bytes per value). All DOFs are included unless
  /// they are streamed to the disk (`all_dofs_streamed`).
  double history_bytes = 0;
  /// Bytes for the matrices and the integrator's vectors (estimate_system_bytes).
  double system_bytes = 0;
  /// Bytes of the output files: CSV tables (17 characters a value), transient.h5 (8 bytes a
  /// value before compression) and all_dofs.npy.
  double output_bytes = 0;

  double memory_bytes() const { return history_bytes + system_bytes; }
};

/// Bytes a run of `model` holds for its matrices (mass, stiffness, damping, gyroscopic, the
/// step's matrix and its sparse LU factors) and the integrator's vectors, from the elements'
/// sizes: 80 bytes per entry of the element matrices, measured on plain shafts as 64.
double estimate_system_bytes(const RotorModel& model);

/// Throws ModelError if the study has no model.
RunSizeEstimate estimate_run_size(const Study& study, bool all_dofs_streamed);

}  // namespace rubdyn
