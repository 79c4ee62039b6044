#include "run_command.hpp"

#include <algorithm>

#include <fmt/format.h>
#include <unistd.h>
#include <chrono>
#include <cstdio>
#include <filesystem>
#include <optional>

#include "interrupt.hpp"
#include "machine_limits.hpp"
#include "output_folder.hpp"
#include "rubdyn/core/error.hpp"
#include "rubdyn/core/units.hpp"
#include "rubdyn/io/deck_study.hpp"
#include "rubdyn/io/study_reader.hpp"
#include "rubdyn/io/transient_output.hpp"
#include "rubdyn/study/run.hpp"
#include "rubdyn/study/run_size.hpp"

namespace rubdyn::cli {
namespace {

namespace fs = std::filesystem;

std::string duration_text(double seconds) {
  if (seconds < 90) return fmt::format("{:.0f} s", seconds);
  if (seconds < 5400) return fmt::format("{:.0f} min", seconds / 60);
  return fmt::format("{:.1f} h", seconds / 3600);
}

// Progress on a terminal as a bar redrawn in place; otherwise a plain line every 10 %. Both give
// the time left, extrapolated from the wall time so far, once the run has gone 2 s (before
// that a step's cost is mostly the start: the factorizations, the first contacts).
class Progress {
 public:
  Progress(double duration, bool quiet)
      : duration_(duration),
        quiet_(quiet),
        terminal_(::isatty(STDOUT_FILENO) == 1),
        start_(std::chrono::steady_clock::now()) {}
  void update(double t) {
    if (quiet_) return;
    const double f = std::min(1.0, t / duration_);
    const double elapsed =
        std::chrono::duration<double>(std::chrono::steady_clock::now() - start_).count();
    const bool estimate = elapsed >= 2.0 && f > 0 && f < 1;
    const std::string left =
        estimate ? fmt::format(", about {} left", duration_text(elapsed * (1 - f) / f)) : "";
    if (terminal_) {
      const int percent = static_cast<int>(100 * f);
      if (percent == last_ && (!estimate || estimated_)) return;
      last_ = percent;
      estimated_ = estimate;
      const int filled = percent / 2;
      fmt::print("\r  [{:<50}] {:3d}%  t = {:.4f} s{}   ",
                 std::string(static_cast<std::size_t>(filled), '#'), percent, t, left);
      std::fflush(stdout);
      return;
    }
    if (estimate && !estimated_) {  // once, early: whether to wait or to stop and rethink
      estimated_ = true;
      fmt::print("  t = {:.6g} s after {}: about {} in all\n", t, duration_text(elapsed),
                 duration_text(elapsed / f));
      std::fflush(stdout);
    }
    if (static_cast<int>(10 * f) > last_) {
      last_ = static_cast<int>(10 * f);
      fmt::print("  {:3d}% t = {:.6g} s{}\n", 10 * last_, t, left);
      std::fflush(stdout);
    }
  }
  void done() {
    if (!quiet_ && terminal_) fmt::print("\n");
  }

 private:
  double duration_;
  bool quiet_, terminal_;
  std::chrono::steady_clock::time_point start_;
  int last_ = -1;
  bool estimated_ = false;
};

void describe(const Screen& screen, const Study& s) {
  const auto& m = *s.model;
  // A deck's import notes reach the screen whatever its quietness, as a model command's do.
  for (const std::string& note : s.model_notes) fmt::print(stderr, "note: {}\n", note);
  screen.print("study \"{}\": model \"{}\" ({}, {} nodes, {} DOFs)\n", s.title, m.name(),
               to_string(m.units()), m.nodes().size(), m.dof_count());
  const std::string speed =
      s.free_spin
          ? fmt::format("free speed from {:.6g} rpm at t = 0 (from the torques)",
                        rad_s_to_rpm(s.speed.speed(0)))
          : fmt::format("speed {:.6g} rpm at t = 0, {:.6g} rpm at t = {:.6g} s",
                        rad_s_to_rpm(s.speed.speed(0)),
                        rad_s_to_rpm(s.speed.speed(s.transient.duration)), s.transient.duration);
  screen.print("  {}; {} unbalance(s), {} interaction(s)\n", speed, s.loads.unbalances.size(),
               s.interactions.size());
  // With several spools: the speed above is the reference's; say how each other one turns.
  const auto& spools = m.spools();
  for (std::size_t k = 1; k < spools.size(); ++k) {
    const auto held =
        std::find_if(s.held_spools.begin(), s.held_spools.end(),
                     [k](const HeldSpool& h) { return h.spool == static_cast<int>(k); });
    screen.print("  spool \"{}\": {}\n", spools[k].name,
                 held != s.held_spools.end()
                     ? fmt::format("held at {:.6g} rpm", rad_s_to_rpm(held->speed))
                     : fmt::format("at {:g} times the speed of \"{}\"", spools[k].speed_ratio,
                                   spools[0].name));
  }
  screen.print("  {} scheme, step {:.3g} s{}, {} steps nominal\n", s.transient.scheme.name,
               s.transient.control.time_step, s.transient.control.adaptive ? " (adaptive)" : "",
               static_cast<long>(std::ceil(s.transient.duration / s.transient.control.time_step)));
  // As `run` will hold it: the all-DOF history streamed to all_dofs.npy.
  const RunSizeEstimate size = estimate_run_size(s, true);
  screen.print("  about {:.3g} recorded times of {:.0f} values{}\n", size.recorded_times,
               size.values_per_time,
               size.all_dofs_per_time > 0
                   ? fmt::format(" and {:.0f} DOFs (these to all_dofs.npy)", size.all_dofs_per_time)
                   : "");
  screen.print(
      "  memory: about {} ({} of histories, {} of matrices and solver); output files: about {}\n",
      bytes_text(size.memory_bytes()), bytes_text(size.history_bytes),
      bytes_text(size.system_bytes), bytes_text(size.output_bytes));
}

// A run that cannot fit in memory, or whose outputs cannot fit on the disk, would fail (or swap)
// only after its hours of work: it is refused before it starts, unless forced.
void check_size(const Study& study, const fs::path& dir, bool force) {
  if (force) return;
  const RunSizeEstimate size = estimate_run_size(study, true);
  const double memory = physical_memory();
  if (memory > 0 && size.memory_bytes() > memory)
    throw InputError(
        {study.path, 0, 0}, "output",
        fmt::format("the run would need about {} of memory ({} of recorded histories: {:.3g} "
                    "times of {:.0f} values; {} of matrices and solver), more than this "
                    "machine's {}: raise [output] every, record fewer probes, or shorten the "
                    "run; --force runs it anyway",
                    bytes_text(size.memory_bytes()), bytes_text(size.history_bytes),
                    size.recorded_times, size.values_per_time, bytes_text(size.system_bytes),
                    bytes_text(memory)));
  const double disk = free_disk(dir);
  if (disk > 0 && size.output_bytes > disk)
    throw InputError(
        {study.path, 0, 0}, "output",
        fmt::format("the output files would take about {} ({:.3g} recorded times{}), more than "
                    "the {} free for {}: raise [output] every, record fewer probes or no "
                    "all_dofs, shorten the run, or write elsewhere (-o); --force runs it anyway",
                    bytes_text(size.output_bytes), size.recorded_times,
                    size.all_dofs_per_time > 0
                        ? fmt::format(", {:.0f} DOFs each in all_dofs.npy", size.all_dofs_per_time)
                        : "",
                    bytes_text(disk), dir.string()));
}

// A study file, or a NASTRAN deck's own transient (its numbers in --units).
Study read_run_study(const RunArgs& args) {
  if (!is_nastran_deck(args.study)) {
    if (args.units)
      throw std::invalid_argument(
          "--units is for a NASTRAN deck: a study states its model's units");
    return read_study_file(args.study);
  }
  if (!args.units)
    throw std::invalid_argument(
        "a NASTRAN deck carries no units: say which system its numbers are in (--units SI or "
        "--units in-lbf-s)");
  return read_deck_study(args.study, *parse_unit_system(*args.units));
}

}  // namespace

int check_study(const std::string& path, bool quiet) {
  const Screen screen(quiet);
  const Study s = read_study_file(path);
  screen.print("{}: valid study\n", path);
  describe(screen, s);
  return 0;
}

int run_study(const RunArgs& args) {
  const Screen screen(args.screen.quiet);
  const Study study = read_run_study(args);
  describe(screen, study);
  const fs::path dir = args.output.empty() ? fs::path(fs::path(args.study).stem().string() + "-run")
                                           : fs::path(args.output);
  check_size(study, dir, args.force);
  // A bad or busy output folder fails now, not after the run.
  const OutputFolder folder = claim_output_folder(dir);
  // The all-DOF history streams into the folder as it is recorded.
  TransientOutputFolder outputs(study, dir);
  if (!args.screen.no_pictures) outputs.start_pictures();  // gnuplot starts during the run
  std::optional<InterruptGuard> guard(std::in_place);
  Progress progress(study.transient.duration, args.screen.quiet);
  RunControl control;
  control.all_dofs = outputs.all_dofs();
  control.progress = [&](double t) {
    progress.update(t);
    return !interrupted();
  };
  const TransientResult result = run(study, control);
  progress.done();
  guard.reset();  // a Ctrl-C while the outputs are written ends the program the usual way

  outputs.write(result, {.pictures = !args.screen.no_pictures});
  const UnitNames u = unit_names(study.model->units());
  screen.print("{}: {} steps, {} Newton iterations, {} rejected, {:.3f} s wall\n",
               to_string(result.status), result.stats.steps, result.stats.newton_iterations,
               result.stats.rejected_steps, result.wall_time);
  for (const ProbePeak& p : probe_peaks(*study.model, result))
    screen.print("  node {}: max radial displacement {:.6g} {} at t = {:.6g} s\n", p.node_id,
                 p.radial, u.length, p.time);
  // Why a run stopped early reaches the user even with -q.
  const bool completed = result.status == TransientResult::Status::Completed;
  if (!result.message.empty()) {
    if (completed)
      screen.print("{}\n", result.message);
    else
      screen.problem("{}\n", result.message);
  }
  for (const std::string& w : result.warnings) fmt::print(stderr, "warning: {}\n", w);
  for (const std::string& n : result.notes) screen.print("  {}\n", n);
  // What the rotor went through: a blade release, a fuse that failed.
  for (const TransientEvent& e : result.events)
    screen.print("  t = {:.6g} s: {}\n", e.time, e.description);
  screen.print("wrote {}/ (summary.json lists the run{})\n", dir.string(),
               args.screen.no_pictures ? "; no pictures" : "; pictures unless gnuplot failed");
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
