// Long computations run on a worker thread while the calling (Python) thread waits without the
// GIL and, every 0.1 s, takes it back to let Python handle signals (Ctrl-C) and to call the
// user's progress function: no Python call on the worker's hot path, so a run costs what it
// costs in C++, and Ctrl-C interrupts it cleanly.
#pragma once

#include <pybind11/pybind11.h>

#include <atomic>
#include <functional>
#include <optional>

namespace rubdyn::python {

struct BackgroundOutcome {
  bool interrupted = false;  ///< Ctrl-C (or another signal's exception) stopped the work
  /// The Python exception raised by a signal handler or by `poll`, to raise once the work ended.
  std::optional<pybind11::error_already_set> error;
};

/// Runs `work` on a worker thread, with `cancel` set once Python raises (Ctrl-C) or `poll`
/// returns false. `poll`, if given, is called with the GIL every 0.1 s while the work runs. An
/// exception from `work` is rethrown here. Call with the GIL held.
BackgroundOutcome run_in_background(const std::function<void()>& work, std::atomic<bool>& cancel,
                                    const std::function<bool()>& poll = {});

}  // namespace rubdyn::python
