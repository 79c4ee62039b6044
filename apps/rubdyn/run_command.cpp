#include "run_command.hpp"

#include <fmt/format.h>
#include <unistd.h>
#include <cstdio>
#include <filesystem>
#include <optional>

#include "interrupt.hpp"
#include "output_folder.hpp"
#include "rubdyn/core/error.hpp"
#include "rubdyn/core/units.hpp"
#include "rubdyn/io/study_reader.hpp"
#include "rubdyn/io/transient_output.hpp"
#include "rubdyn/study/run.hpp"
#include "rubdyn/study/run_size.hpp"

namespace rubdyn::cli {
namespace {

namespace fs = std::filesystem;

std::string bytes_text(double bytes) {
  if (bytes >= 1e9) return fmt::format("{:.3g} GB", bytes / 1e9);
  return fmt::format("{:.3g} MB", bytes / 1e6);
}

// Progress on a terminal as a bar redrawn in place; otherwise a plain line every 10 %.
class Progress {
 public:
  Progress(double duration, bool quiet)
      : duration_(duration), quiet_(quiet), terminal_(::isatty(STDOUT_FILENO) == 1) {}
  void update(double t) {
    if (quiet_) return;
    const double f = std::min(1.0, t / duration_);
    if (terminal_) {
      const int percent = static_cast<int>(100 * f);
      if (percent == last_) return;
      last_ = percent;
      const int filled = percent / 2;
      fmt::print("\r  [{:<50}] {:3d}%  t = {:.4f} s",
                 std::string(static_cast<std::size_t>(filled), '#'), percent, t);
      std::fflush(stdout);
    } else if (static_cast<int>(10 * f) > last_) {
      last_ = static_cast<int>(10 * f);
      fmt::print("  {:3d}% t = {:.6g} s\n", 10 * last_, t);
      std::fflush(stdout);
    }
  }
  void done() {
    if (!quiet_ && terminal_) fmt::print("\n");
  }

 private:
  double duration_;
  bool quiet_, terminal_;
  int last_ = -1;
};

void describe(const Study& s) {
  const auto& m = *s.model;
  fmt::print("study \"{}\": model \"{}\" ({}, {} nodes, {} DOFs)\n", s.title, m.name(),
             to_string(m.units()), m.nodes().size(), m.dof_count());
  fmt::print(
      "  speed {:.6g} rpm at t = 0, {:.6g} rpm at t = {:.6g} s; {} unbalance(s), {} "
      "interaction(s)\n",
      rad_s_to_rpm(s.speed.speed(0)), rad_s_to_rpm(s.speed.speed(s.transient.duration)),
      s.transient.duration, s.loads.unbalances.size(), s.interactions.size());
  fmt::print("  {} scheme, step {:.3g} s{}, {} steps nominal\n", s.transient.scheme.name,
             s.transient.control.time_step, s.transient.control.adaptive ? " (adaptive)" : "",
             static_cast<long>(std::ceil(s.transient.duration / s.transient.control.time_step)));
  const RunSizeEstimate size = estimate_run_size(s);
  fmt::print("  about {:.3g} recorded times of {:.0f} values: {} of histories in memory\n",
             size.recorded_times, size.values_per_time, bytes_text(size.history_bytes));
}

// This machine's physical memory in bytes (0 if unknown).
double physical_memory() {
  const long pages = ::sysconf(_SC_PHYS_PAGES), page = ::sysconf(_SC_PAGE_SIZE);
  return pages > 0 && page > 0 ? static_cast<double>(pages) * static_cast<double>(page) : 0.0;
}

// A run whose histories cannot fit in memory would fail (or swap) only after its hours of work:
// it is refused before it starts, unless forced.
void check_size(const Study& study, bool force) {
  const RunSizeEstimate size = estimate_run_size(study);
  const double memory = physical_memory();
  if (force || memory == 0.0 || size.history_bytes <= memory) return;
  throw InputError({study.path, 0, 0}, "output",
                   fmt::format("the run would hold about {} of recorded histories ({:.3g} times of "
                               "{:.0f} values), more than this machine's {} of memory: raise "
                               "[output] every, record fewer probes or no all_dofs, or shorten "
                               "the run; --force runs it anyway",
                               bytes_text(size.history_bytes), size.recorded_times,
                               size.values_per_time, bytes_text(memory)));
}

}  // namespace

int check_study(const std::string& path) {
  const Study s = read_study_file(path);
  fmt::print("{}: valid study\n", path);
  describe(s);
  return 0;
}

int run_study(const RunArgs& args) {
  const Study study = read_study_file(args.study);
  if (!args.quiet) describe(study);
  check_size(study, args.force);
  const fs::path dir = args.output.empty() ? fs::path(fs::path(args.study).stem().string() + "-run")
                                           : fs::path(args.output);
  // A bad or busy output folder fails now, not after the run.
  const OutputFolder folder = claim_output_folder(dir);
  std::optional<InterruptGuard> guard(std::in_place);
  Progress progress(study.transient.duration, args.quiet);
  RunControl control;
  control.progress = [&](double t) {
    progress.update(t);
    return !interrupted();
  };
  const TransientResult result = run(study, control);
  progress.done();
  guard.reset();  // a Ctrl-C while the outputs are written ends the program the usual way

  write_transient_outputs(study, result, dir);
  const UnitNames u = unit_names(study.model->units());
  fmt::print("{}: {} steps, {} Newton iterations, {} rejected, {:.3f} s wall\n",
             to_string(result.status), result.stats.steps, result.stats.newton_iterations,
             result.stats.rejected_steps, result.wall_time);
  for (const ProbePeak& p : probe_peaks(*study.model, result))
    fmt::print("  node {}: max radial displacement {:.6g} {} at t = {:.6g} s\n", p.node_id,
               p.radial, u.length, p.time);
  if (!result.message.empty()) fmt::print("{}\n", result.message);
  for (const std::string& w : result.warnings) fmt::print(stderr, "warning: {}\n", w);
  fmt::print("wrote {}/ (summary.json lists the run; pictures unless gnuplot failed)\n",
             dir.string());
  switch (result.status) {
    case TransientResult::Status::Completed:
      return 0;
    case TransientResult::Status::Interrupted:
      return 130;
    default:
      return 4;  // diverged or failed: the outputs hold what was computed
  }
}

}  // namespace rubdyn::cli
