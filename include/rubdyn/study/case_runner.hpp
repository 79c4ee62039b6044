// Runs independent cases on worker threads: sweeps, stability curves and validation claims.
// Each worker takes the next case index from an atomic counter until none is left or `stop()`
// turns true; each case must own what it changes (studies are values, models immutable), so
// nothing mutable is shared between cases. Distribution across processes (MPI) is the caller's:
// it hands each process its share of the indices.
#pragma once

#include <atomic>
#include <chrono>
#include <condition_variable>
#include <cstddef>
#include <exception>
#include <functional>
#include <mutex>
#include <thread>
#include <vector>

namespace rubdyn {

class CaseRunner {
 public:
  /// Runs case `index`; returns false if it was abandoned because `stop()` turned true (it is
  /// not counted as done). An exception stops every worker and is rethrown by wait().
  using Job = std::function<bool(std::size_t index, const std::function<bool()>& stop)>;

  /// Starts min(threads, count) workers (at least 1 when count > 0) over indices 0 … count − 1.
  CaseRunner(std::size_t count, int threads, Job job, std::function<bool()> stop = {});
  ~CaseRunner();  ///< stops taking cases and joins the workers
  CaseRunner(const CaseRunner&) = delete;
  CaseRunner& operator=(const CaseRunner&) = delete;

  /// Waits until a case finishes or `timeout` passes; true once every worker has ended.
  bool wait_for(std::chrono::milliseconds timeout);
  /// Joins the workers; rethrows the first exception of a job.
  void wait();
  /// Cases finished so far.
  std::size_t done() const { return done_.load(); }

 private:
  void work();
  std::size_t count_;
  Job job_;
  std::function<bool()> stop_;
  std::atomic<std::size_t> next_{0}, done_{0};
  std::atomic<bool> broken_{false};
  std::mutex mutex_;
  std::condition_variable changed_;
  int running_ = 0;
  std::exception_ptr error_;
  std::vector<std::thread> threads_;
};

/// Runs every case and waits (CaseRunner); rethrows the first exception of a job.
void run_cases(std::size_t count, int threads, const CaseRunner::Job& job,
               std::function<bool()> stop = {});

}  // namespace rubdyn
