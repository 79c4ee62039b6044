#include "sweep_runner.hpp"

#include <fmt/format.h>

#include "rubdyn/io/transient_output.hpp"

namespace rubdyn::cli {

SweepCases::SweepCases(std::vector<CaseJob> jobs, int threads, std::function<bool()> stop,
                       std::function<void(const SweepRecord&)> finished,
                       std::function<bool(std::size_t)> claim)
    : jobs_(std::move(jobs)),
      finished_(std::move(finished)),
      claim_(std::move(claim)),
      runner_(
          jobs_.size(), threads,
          [this](std::size_t k, const std::function<bool()>& s) { return run(k, s); },
          std::move(stop)) {}

bool SweepCases::run(std::size_t k, const std::function<bool()>& stop) {
  const CaseJob& job = jobs_[k];
  if (claim_ && !claim_(job.id)) return true;  // another process runs it: on to the next
  std::string write_error;
  std::optional<SweepRecord> record =
      run_case(job.id, *job.values, *job.study, stop, [&](const TransientResult& result) {
        if (!job.history_dir) return;
        try {
          const std::lock_guard<std::mutex> lock(outputs_);
          TransientOutputFolder(*job.study, *job.history_dir)
              .write(result, {.pictures = job.pictures});
        } catch (const std::exception& e) {
          write_error = e.what();
        }
      });
  if (!record) return false;
  if (!write_error.empty()) {
    // A case whose kept outputs are missing (a full disk) is not complete; the sweep goes on.
    record->status = "failed";
    record->message += fmt::format("{}the full outputs could not be written: {}",
                                   record->message.empty() ? "" : "; ", write_error);
  }
  finished_(*record);
  ++recorded_;
  if (record->status != "completed") ++failures_;
  return true;
}

}  // namespace rubdyn::cli
