#include "sweep_command.hpp"

#include <fmt/format.h>
#include <algorithm>
#include <chrono>
#include <filesystem>
#include <map>
#include <set>
#include <thread>

#include "interrupt.hpp"
#include "io/detail/atomic_file.hpp"
#include "io/detail/case_claims.hpp"
#include "io/detail/gnuplot.hpp"
#include "io/detail/sweep_journal.hpp"
#include "machine_limits.hpp"
#include "mpi_context.hpp"
#include "output_folder.hpp"
#include "rubdyn/core/error.hpp"
#include "rubdyn/io/sweep_output.hpp"
#include "rubdyn/io/sweep_reader.hpp"
#include "rubdyn/io/sweep_studies.hpp"
#include "rubdyn/study/run_size.hpp"
#include "sweep_progress.hpp"
#include "sweep_runner.hpp"

namespace rubdyn::cli {
namespace {

namespace fs = std::filesystem;

// Messages from a worker rank to rank 0: its running counts of recorded and not completed cases,
// then, once its cases are done, kDone (value 1 if it was interrupted, 2 after an error).
constexpr int kTagRecorded = 1, kTagFailures = 2, kTagDone = 3;

struct Prepared {
  SweepDefinition sweep;
  SweepInputs inputs;
  std::vector<Study> studies;
  std::string fingerprint;
  UnitSystem units = UnitSystem::SI;
};

Prepared prepare(const std::string& path) {
  Prepared p;
  p.sweep = read_sweep_file(path);
  p.inputs = read_sweep_inputs(p.sweep);
  p.studies = sweep_case_studies(p.sweep, p.inputs);
  p.fingerprint = sweep_fingerprint(p.sweep, p.inputs);
  p.units = p.studies.front().model->units();
  return p;
}

std::string design_text(const SweepDefinition& s) {
  return s.design == SweepDefinition::Design::MonteCarlo
             ? fmt::format("Monte Carlo draws, seed {}", s.seed)
             : fmt::format("combine = \"{}\"", to_string(s.design));
}

void describe(const Screen& screen, const Prepared& p) {
  const SweepDefinition& s = p.sweep;
  screen.print("sweep \"{}\": {} cases ({}) of study {}\n", s.title, s.cases.size(), design_text(s),
               s.study_path);
  for (std::size_t k = 0; k < s.parameters.size(); ++k) {
    std::set<double> distinct;
    for (const auto& row : s.cases) distinct.insert(row[k]);
    screen.print("  {}: {} value(s) from {} to {}\n", s.parameters[k].path, distinct.size(),
                 *distinct.begin(), *distinct.rbegin());
  }
}

// A sweep whose cases at once cannot fit in memory, or whose kept histories cannot fit on the
// disk, would fail only after hours: it is refused before it starts, unless forced. Each case
// holds its histories in memory (all DOFs too) while it runs; `threads` run at once per process.
void check_size(const Prepared& p, const fs::path& dir, int threads, bool root) {
  double largest = 0, kept = 0;
  std::size_t largest_case = 0;
  for (std::size_t c = 0; c < p.studies.size(); ++c) {
    const RunSizeEstimate size = estimate_run_size(p.studies[c], false);
    if (size.memory_bytes() > largest) {
      largest = size.memory_bytes();
      largest_case = c;
    }
    if (std::find(p.sweep.keep_histories.begin(), p.sweep.keep_histories.end(), c) !=
        p.sweep.keep_histories.end())
      kept += size.output_bytes;
  }
  const double at_once = largest * static_cast<double>(std::min<std::size_t>(
                                       static_cast<std::size_t>(threads), p.studies.size()));
  const double memory = physical_memory();
  if (memory > 0 && at_once > memory)
    throw InputError(
        {p.sweep.path, 0, 0}, "output",
        fmt::format("{} case(s) at once would need about {} of memory (case {}, the largest: {}), "
                    "more than this machine's {}: run fewer at once (-j), raise the study's "
                    "[output] every or record fewer probes or no all_dofs; --force runs it anyway",
                    std::min<std::size_t>(static_cast<std::size_t>(threads), p.studies.size()),
                    bytes_text(at_once), largest_case, bytes_text(largest), bytes_text(memory)));
  const double disk = root ? free_disk(dir) : 0.0;
  if (disk > 0 && kept > disk)
    throw InputError({p.sweep.path, 0, 0}, "output.keep_histories",
                     fmt::format("the kept cases' outputs would take about {}, more than the {} "
                                 "free for {}: keep fewer cases or write elsewhere (-o); --force "
                                 "runs it anyway",
                                 bytes_text(kept), bytes_text(disk), dir.string()));
}

// Removes what an earlier run of this sweep wrote into `dir` (only the sweep's own files).
void wipe(const fs::path& dir, const SweepDefinition& sweep) {
  for (const fs::path& f : journal_files(dir)) fs::remove(f);
  for (const char* f : {"results.h5", "cases.csv", "summary.json"}) fs::remove(dir / f);
  for (const SweepPlot& p : sweep.plots) remove_pictures(dir / p.name);
  fs::remove_all(dir / "cases");
}

// Rank 0: the folder claimed (locked until the command ends) and made ready, the ids already
// recorded. Returns [status, ids...].
std::vector<long> prepare_folder(const fs::path& dir, const Prepared& p, bool restart,
                                 OutputFolder& folder) {
  folder = claim_output_folder(dir);
  if (restart) wipe(dir, p.sweep);
  // Read (and check) the journals first: a sweep refused for a changed definition must leave
  // the earlier sweep's files, summary.json included, as they were.
  const JournalContents journals = read_journals(dir, p.fingerprint, p.sweep, p.units);
  fs::remove(dir / "summary.json");  // the folder is complete again only when it is rewritten
  for (const std::string& note : journals.notes) fmt::print(stderr, "note: {}\n", note);
  write_cases_csv(dir, {&p.sweep, p.fingerprint, p.units, 0.0});
  std::vector<long> out{0};
  for (const auto& [id, r] : journals.records) out.push_back(static_cast<long>(id));
  return out;
}

// Rank 0, at the end: merges the journals into the final files. Returns the exit code.
// `per_rank`: the cases each process recorded in this run (rank order).
int finish(const Screen& screen, const fs::path& dir, const Prepared& p, bool stopped,
           bool pictures, double wall_time, const std::vector<long>& per_rank) {
  const JournalContents all = read_journals(dir, p.fingerprint, p.sweep, p.units);
  const SweepOutputContext context{&p.sweep, p.fingerprint, p.units, wall_time};
  std::map<std::string, std::size_t> counts;
  for (const auto& [id, r] : all.records) ++counts[r.status];
  const std::size_t total = p.sweep.cases.size();
  if (all.records.size() < total) {
    // Why the sweep ended early reaches the user even with -q.
    screen.problem("{}: {} of {} cases recorded in {}; rerun the same command to run the rest\n",
                   stopped ? "interrupted" : "stopped", all.records.size(), total, dir.string());
    return stopped ? 130 : 3;
  }
  write_results_csv(dir, context, all.records);
  for (const fs::path& f : journal_files(dir))
    if (f.filename() != "results.csv") fs::remove(f);  // merged into results.csv
  const bool h5 = write_results_h5(dir, context, all.records);
  nlohmann::json summary = sweep_summary(context, all.records);
  if (!h5) summary["hdf5_skipped"] = "results.h5 not written: rubdyn was built without HDF5";
  summary["cases_per_rank"] = per_rank;
  std::map<std::string, std::string> plot_errors;
  if (pictures)
    plot_errors = write_sweep_plots(dir, context, all.records);
  else
    summary["pictures"] = "not drawn: pictures were not asked for (--no-pictures)";
  if (!plot_errors.empty()) summary["pictures_error"] = plot_errors;
  write_file_atomically(dir / "summary.json", summary.dump(1));

  screen.print("{} cases: {} completed, {} diverged, {} failed\n", total, counts["completed"],
               counts["diverged"], counts["failed"]);
  // Cases that did not complete and pictures not made are said even with -q.
  std::size_t shown = 0;
  for (const auto& [id, r] : all.records)
    if (r.status != "completed" && shown++ < 5)
      screen.problem("  case {} {}: {}\n", id, r.status, r.message);
  for (const auto& [name, error] : plot_errors)
    screen.problem("  picture {} not made: {}\n", name, error);
  screen.print("wrote {}/ (results.csv, {}{} picture(s), summary.json)\n", dir.string(),
               h5 ? "results.h5, " : "", pictures ? p.sweep.plots.size() - plot_errors.size() : 0);
  return counts["completed"] == total ? 0 : 4;
}

}  // namespace

int check_sweep(const std::string& path, bool quiet) {
  const Screen screen(quiet);
  const Prepared p = prepare(path);
  screen.print("{}: valid sweep\n", path);
  describe(screen, p);
  screen.print(
      "  every case's study reads without error; {} picture(s), {} case(s) keep full "
      "histories\n",
      p.sweep.plots.size(), p.sweep.keep_histories.size());
  return 0;
}

int run_sweep(const SweepArgs& args) {
  const Screen screen(args.screen.quiet);
  const auto start = std::chrono::steady_clock::now();
  MpiContext mpi;
  const bool root = mpi.rank() == 0;
  const fs::path dir = args.output.empty()
                           ? fs::path(fs::path(args.sweep).stem().string() + "-sweep")
                           : fs::path(args.output);
  const int threads =
      args.jobs > 0
          ? args.jobs
          : (mpi.active() ? 1 : std::max(1, static_cast<int>(std::thread::hardware_concurrency())));
  std::optional<Prepared> prepared;
  std::exception_ptr failure;
  try {
    prepared.emplace(prepare(args.sweep));
    if (!args.force) check_size(*prepared, dir, threads, root);
  } catch (...) {
    if (!mpi.active()) throw;
    failure = std::current_exception();
  }
  // Every rank must agree before the next collective call, or one would wait for ever.
  if (mpi.max_over_ranks(failure ? 1 : 0) != 0) {
    if (root && failure) std::rethrow_exception(failure);  // the usual case: the same error
    if (failure) {
      try {
        std::rethrow_exception(failure);
      } catch (const std::exception& e) {
        fmt::print(stderr, "error on rank {}: {}\n", mpi.rank(), e.what());
      }
    }
    return 1;
  }
  const Prepared& p = *prepared;
  const SweepDefinition& sweep = p.sweep;

  std::vector<long> shared;  // from rank 0: status, then the ids recorded before
  OutputFolder folder;       // rank 0 holds the folder's lock for the whole sweep
  if (root) {
    try {
      shared = prepare_folder(dir, p, args.restart, folder);
      if (mpi.size() > 1 && shared.front() == 0) start_claims(dir);
    } catch (const std::exception& e) {
      if (!mpi.active()) throw;
      fmt::print(stderr, "error: {}\n", e.what());
      shared = {dynamic_cast<const InputError*>(&e) != nullptr ? 1L : 3L};
    }
  }
  mpi.broadcast(shared);
  if (shared.front() != 0) return static_cast<int>(shared.front());
  const std::set<std::size_t> earlier(shared.begin() + 1, shared.end());

  // Every rank goes through all the cases still to run, each from its own share of the list on,
  // and runs those it claims first (io/detail/case_claims.hpp): a rank done early takes the
  // others' cases. What runs depends only on what is recorded, so a restart with another rank
  // count works as well.
  std::vector<std::size_t> remaining;
  for (std::size_t c = 0; c < sweep.cases.size(); ++c)
    if (earlier.count(c) == 0) remaining.push_back(c);
  std::rotate(remaining.begin(),
              remaining.begin() + static_cast<std::ptrdiff_t>(remaining.size() *
                                                              static_cast<std::size_t>(mpi.rank()) /
                                                              static_cast<std::size_t>(mpi.size())),
              remaining.end());
  std::optional<CaseClaims> claims;
  if (mpi.size() > 1) claims.emplace(dir / kClaimsFolderName);
  std::vector<CaseJob> jobs;
  for (const std::size_t c : remaining) {
    CaseJob job{c, &p.studies[c], &sweep.cases[c], std::nullopt, !args.screen.no_pictures};
    if (std::find(sweep.keep_histories.begin(), sweep.keep_histories.end(), c) !=
        sweep.keep_histories.end())
      job.history_dir = dir / "cases" / fmt::format("case-{:04d}", c);
    jobs.push_back(std::move(job));
  }
  if (root) {
    describe(screen, p);
    screen.print("  {} recorded before, {} to run on {} rank(s) x {} thread(s); results in {}/\n",
                 earlier.size(), remaining.size(), mpi.size(), threads, dir.string());
  }

  int local_state = 0;         // 0 done, 1 interrupted, 2 error
  std::vector<long> per_rank;  // on rank 0: the cases each rank recorded in this run
  std::map<int, long> remote_recorded, remote_failures;
  int ranks_done = 0;
  try {
    std::vector<std::string> paths;
    for (const auto& q : sweep.parameters) paths.push_back(q.path);
    SweepJournal journal(journal_path(dir, mpi.rank(), mpi.size()),
                         table_preamble(p.fingerprint, p.units), sweep_csv_header(paths, p.units));
    const InterruptGuard guard;
    SweepProgress progress(sweep.cases.size(), earlier.size(), args.screen.quiet || !root);
    SweepCases pool(
        std::move(jobs), threads, [] { return interrupted(); },
        [&journal](const SweepRecord& r) { journal.append(sweep_csv_line(r)); },
        claims ? std::function<bool(std::size_t)>(
                     [&claims](std::size_t id) { return claims->claim(id); })
               : std::function<bool(std::size_t)>());
    long sent_recorded = 0, sent_failures = 0;
    auto exchange = [&]() {
      if (root) {
        while (auto m = mpi.poll()) {
          if (m->tag == kTagRecorded) remote_recorded[m->source] = m->value;
          if (m->tag == kTagFailures) remote_failures[m->source] = m->value;
          if (m->tag == kTagDone) {
            ++ranks_done;
            local_state = std::max(local_state, static_cast<int>(m->value));
          }
        }
        std::size_t done = pool.recorded(), failed = pool.failures();
        for (const auto& [rank, n] : remote_recorded) done += static_cast<std::size_t>(n);
        for (const auto& [rank, n] : remote_failures) failed += static_cast<std::size_t>(n);
        progress.update(done, failed);
      } else {
        const auto failures = static_cast<long>(pool.failures());
        const auto recorded = static_cast<long>(pool.recorded());
        if (failures != sent_failures) mpi.send_to_root(kTagFailures, sent_failures = failures);
        if (recorded != sent_recorded) mpi.send_to_root(kTagRecorded, sent_recorded = recorded);
      }
    };
    while (!pool.wait_for(std::chrono::milliseconds(100))) exchange();
    try {
      pool.wait();
    } catch (const std::exception& e) {
      fmt::print(stderr, "error on rank {}: {}\n", mpi.rank(), e.what());
      local_state = 2;
    }
    if (interrupted()) local_state = std::max(local_state, 1);
    exchange();
    if (!root) mpi.send_to_root(kTagDone, local_state);
    while (root && ranks_done < mpi.size() - 1) {
      std::this_thread::sleep_for(std::chrono::milliseconds(50));
      exchange();
    }
    progress.finish();
    if (root) {
      per_rank.assign(static_cast<std::size_t>(mpi.size()), 0);
      per_rank[0] = static_cast<long>(pool.recorded());
      for (const auto& [rank, n] : remote_recorded) per_rank[static_cast<std::size_t>(rank)] = n;
      if (claims) remove_claims(dir);
    }
    // The journal is closed here, before rank 0 rewrites results.csv.
  } catch (const std::exception& e) {
    // Outside a case (journal, threads): the other ranks would wait for this one's messages for
    // ever, so all stop now; what is in the journals stays for a restart.
    if (!mpi.active()) throw;
    fmt::print(stderr, "error on rank {}: {}; stopping every rank\n", mpi.rank(), e.what());
    mpi.abort(3);
  }

  std::vector<long> code{0};
  if (root) {
    try {
      const double wall =
          std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
      code[0] = finish(screen, dir, p, local_state == 1, !args.screen.no_pictures, wall, per_rank);
      if (local_state == 2 && code[0] == 0) code[0] = 3;
    } catch (const std::exception& e) {
      if (!mpi.active()) throw;
      fmt::print(stderr, "error: {}\n", e.what());
      code[0] = 3;
    }
  }
  mpi.broadcast(code);
  return static_cast<int>(code.front());
}

}  // namespace rubdyn::cli
