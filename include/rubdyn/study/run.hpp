// Runs a study: the one place where a Study becomes the systems it describes (the model with the
// study's damping, its linear system, the interaction elements, the transient system over the
// DOFs that move) and is integrated in time. The command line, the sweeps, the stability maps,
// the validation claims and the benchmarks all run studies through here.
#pragma once

#include <atomic>
#include <functional>
#include <memory>
#include <vector>

#include "rubdyn/analysis/rotor_transient_system.hpp"
#include "rubdyn/analysis/transient_analysis.hpp"
#include "rubdyn/study/study.hpp"

namespace rubdyn {

/// What a study builds, ready to integrate or to analyse (e.g. a steady-rub stability).
/// Everything is owned (shared and immutable), so a StudySystem outlives the Study it came from.
struct StudySystem {
  std::shared_ptr<const RotorModel> model;  ///< with the study's damping
  std::shared_ptr<const LinearRotorSystem> linear;
  std::vector<std::shared_ptr<const ForceElement>> interactions;
  /// Integrates the DOFs that a load, an interaction or the given initial state moves.
  std::shared_ptr<const RotorTransientSystem> transient;
  /// The rotor after each blade release, from its time on (ascending).
  std::vector<SystemChange> changes;
};

/// Checks what build() checks without assembling anything: the transient settings (duration,
/// step, recording), the damping and the interaction elements. Throws ModelError.
void check_study(const Study& study);

/// Builds the study's systems. Throws ModelError for a study that cannot be built (no model,
/// an interaction on a missing node, duplicate interaction names, a mis-sized initial state).
StudySystem build(const Study& study);

struct RunControl {
  /// Called after each accepted step with its time (s); returning false stops the run cleanly
  /// (status Interrupted, what was computed is kept).
  std::function<bool(double)> progress;
  /// If given, the run stops the same way once it reads true (checked after each accepted step,
  /// without a call): how another thread, a signal handler or an interpreter cancels a run
  /// without a callback on every step. The flag must outlive the run.
  const std::atomic<bool>* cancel = nullptr;
  /// If given, the all-DOF history (with [output] all_dofs) goes here as it is recorded
  /// instead of into TransientResult::all_dofs. It must outlive the run.
  HistorySink* all_dofs = nullptr;
};

/// Builds and runs the study's transient. Never throws for a run that diverges or fails: the
/// result's status and message say what happened and its histories keep what was computed.
/// Throws ModelError or SolverError when the study cannot be built or its start cannot be found
/// (e.g. no static equilibrium); an exception from a force element other than RecoverableError
/// propagates (solvers/second_order_system.hpp).
TransientResult run(const Study& study, const RunControl& control = {});

/// Runs an already built study (the same as run(study) when `system` is build(study)).
TransientResult run(const StudySystem& system, const TransientSettings& settings,
                    const RunControl& control = {});

}  // namespace rubdyn
