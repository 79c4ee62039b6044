#include "rubdyn/study/case_runner.hpp"

#include <algorithm>

namespace rubdyn {

CaseRunner::CaseRunner(std::size_t count, int threads, Job job, std::function<bool()> stop)
    : count_(count), job_(std::move(job)), stop_(std::move(stop)) {
  const std::size_t n = std::min(static_cast<std::size_t>(std::max(1, threads)), count_);
  running_ = static_cast<int>(n);
  for (std::size_t i = 0; i < n; ++i) threads_.emplace_back([this] { work(); });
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
    try {
      if (!job_(k, stopped)) break;
      ++done_;
    } catch (...) {
      const std::lock_guard<std::mutex> lock(mutex_);
      if (!error_) error_ = std::current_exception();
      broken_.store(true);
    }
    changed_.notify_all();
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
