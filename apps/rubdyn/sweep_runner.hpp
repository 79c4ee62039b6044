// Runs the cases of a sweep on worker threads (CaseRunner, study/case_runner.hpp): each case runs
// its own Study (study/sweep.hpp run_case) and becomes a record of its metrics, and the cases
// that keep their histories write their full outputs.
#pragma once

#include <atomic>
#include <chrono>
#include <filesystem>
#include <functional>
#include <mutex>
#include <optional>
#include <vector>

#include "rubdyn/study/case_runner.hpp"
#include "rubdyn/study/sweep.hpp"

namespace rubdyn::cli {

struct CaseJob {
  std::size_t id = 0;
  const Study* study = nullptr;
  const std::vector<double>* values = nullptr;
  std::optional<std::filesystem::path> history_dir;  ///< write the full run outputs here
  bool pictures = true;                              ///< with history_dir: draw its pictures
};

/// `finished(record)` is called on the worker's thread for each recorded case and must be
/// thread-safe; an exception from it stops the cases and is rethrown by wait(). With `claim`,
/// a case runs only if claim(id) returns true (shared among processes: io/detail/case_claims.hpp);
/// the others are passed over.
class SweepCases {
 public:
  SweepCases(std::vector<CaseJob> jobs, int threads, std::function<bool()> stop,
             std::function<void(const SweepRecord&)> finished,
             std::function<bool(std::size_t)> claim = {});

  /// Waits until a case finishes or `timeout` passes; true once every worker has ended.
  bool wait_for(std::chrono::milliseconds timeout) { return runner_.wait_for(timeout); }
  /// Joins the workers; rethrows the first exception of a `finished` callback.
  void wait() { runner_.wait(); }
  std::size_t recorded() const { return recorded_.load(); }
  std::size_t failures() const { return failures_.load(); }

 private:
  bool run(std::size_t k, const std::function<bool()>& stop);
  std::vector<CaseJob> jobs_;
  std::function<void(const SweepRecord&)> finished_;
  std::function<bool(std::size_t)> claim_;
  std::mutex outputs_;  // HDF5 is not thread-safe: one case writes its histories at a time
  std::atomic<std::size_t> failures_{0}, recorded_{0};
  CaseRunner runner_;  // last: its workers start once the members above exist
};

}  // namespace rubdyn::cli
