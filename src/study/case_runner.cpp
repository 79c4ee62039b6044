#include "rubdyn/study/case_runner.hpp"

#include <algorithm>

namespace rubdyn {

CaseRunner::CaseRunner(std::size_t count, int threads, Job job, std::function<bool()> stop)
    : count_(count), job_(std::move(job)), stop_(std::move(stop)) {
  const std::size_t n = std::min(static_cast<std::size_t>(std::max(1, threads)), count_);
  running_ = static_cast<int>(n);
  try {
    for (std::size_t i = 0; i < n; ++i) threads_.emplace_back([this] { work(); });
  } catch (...) {  // no thread to be had: stop the ones started before leaving
    broken_.store(true);
    for (std::thread& t : threads_) t.join();
    throw;
  }
}

CaseRunner::~CaseRunner() {
  broken_.store(true);  // unwinding: take no further case
  for (std::thread& t : threads_)
    if (t.joinable()) t.join();
}

void CaseRunner::work() {
  const std::function<bool()> stopped = [this] { return broken_.load() || (stop_ && stop_()); };
  while (!stopped()) {
    const std::size_t k = next_.fetch_add(1);
    if (k >= count_) break;
    bool finished = false;
    try {
      finished = job_(k, stopped);
    } catch (...) {
      const std::lock_guard<std::mutex> lock(mutex_);
      if (!error_) error_ = std::current_exception();
      broken_.store(true);
    }
    {
      // Counted under the lock, so that wait_for() cannot miss the change.
      const std::lock_guard<std::mutex> lock(mutex_);
      if (finished) ++done_;
    }
    changed_.notify_all();
    if (!finished) break;
  }
  const std::lock_guard<std::mutex> lock(mutex_);
  --running_;
  changed_.notify_all();
}

bool CaseRunner::wait_for(std::chrono::milliseconds timeout) {
  std::unique_lock<std::mutex> lock(mutex_);
  const std::size_t seen = done_.load();
  changed_.wait_for(lock, timeout, [&] { return running_ == 0 || done_.load() != seen; });
  return running_ == 0;
}

void CaseRunner::wait() {
  for (std::thread& t : threads_)
    if (t.joinable()) t.join();
  if (error_) std::rethrow_exception(error_);
}

void run_cases(std::size_t count, int threads, const CaseRunner::Job& job,
               std::function<bool()> stop) {
  CaseRunner runner(count, threads, job, std::move(stop));
  runner.wait();
}

}  // namespace rubdyn
