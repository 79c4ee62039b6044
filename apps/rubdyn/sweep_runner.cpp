#include "sweep_runner.hpp"

#include <fmt/format.h>
#include <chrono>
#include <limits>

#include "rubdyn/analysis/transient_metrics.hpp"
#include "rubdyn/io/transient_output.hpp"
#include "rubdyn/study/run.hpp"

namespace rubdyn::cli {

std::optional<SweepRecord> run_sweep_case(const CaseJob& job, const std::function<bool()>& stop,
                                          std::mutex& outputs) {
  SweepRecord record;
  record.id = job.id;
  record.values = *job.values;
  const Study& study = *job.study;
  const auto start = std::chrono::steady_clock::now();
  try {
    RunControl control;
    control.progress = [&](double) { return !stop(); };
    const TransientResult result = run(study, control);
    if (result.status == TransientResult::Status::Interrupted) return std::nullopt;
    record.status = std::string(to_string(result.status));
    record.message = result.message;
    record.metrics = metric_values(transient_metrics(*study.model, result));
    if (job.history_dir) {
      try {
        const std::lock_guard<std::mutex> lock(outputs);
        write_transient_outputs(study, result, *job.history_dir);
      } catch (const std::exception& e) {
        record.message += fmt::format("{}the full outputs could not be written: {}",
                                      record.message.empty() ? "" : "; ", e.what());
      }
    }
  } catch (const std::exception& e) {
    if (stop()) return std::nullopt;
    record.status = "failed";
    record.message = e.what();
    record.metrics.assign(kMetricColumns.size(), std::numeric_limits<double>::quiet_NaN());
    record.metrics[static_cast<std::size_t>(metric_index("wall_time"))] =
        std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
  }
  return record;
}

CasePool::CasePool(std::vector<CaseJob> jobs, int threads, std::function<bool()> stop,
                   std::function<void(const SweepRecord&)> finished)
    : jobs_(std::move(jobs)), stop_(std::move(stop)), finished_(std::move(finished)) {
  const int n = std::max(1, std::min<int>(threads, static_cast<int>(jobs_.size())));
  running_ = jobs_.empty() ? 0 : n;
  for (int i = 0; i < running_; ++i) threads_.emplace_back([this] { work(); });
}

CasePool::~CasePool() {
  broken_.store(true);  // unwinding: take no further case
  for (std::thread& t : threads_)
    if (t.joinable()) t.join();
}

void CasePool::work() {
  const auto stopped = [this] { return broken_.load() || stop_(); };
  while (!stopped()) {
    const std::size_t k = next_.fetch_add(1);
    if (k >= jobs_.size()) break;
    try {
      const std::optional<SweepRecord> r = run_sweep_case(jobs_[k], stopped, outputs_);
      if (!r) break;
      finished_(*r);
      if (r->status != "completed") ++failures_;
      ++recorded_;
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

bool CasePool::wait_for(std::chrono::milliseconds timeout) {
  std::unique_lock<std::mutex> lock(mutex_);
  const std::size_t seen = recorded_.load();
  changed_.wait_for(lock, timeout, [&] { return running_ == 0 || recorded_.load() != seen; });
  return running_ == 0;
}

void CasePool::wait() {
  for (std::thread& t : threads_)
    if (t.joinable()) t.join();
  if (error_) std::rethrow_exception(error_);
}

}  // namespace rubdyn::cli
