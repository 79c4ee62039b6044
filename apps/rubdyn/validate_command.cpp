#include "validate_command.hpp"

#include <fmt/format.h>

#include <algorithm>
#include <chrono>
#include <cstdio>
#include <filesystem>
#include <mutex>
#include <stdexcept>

#include "output_folder.hpp"
#include "rubdyn/study/case_runner.hpp"
#include "rubdyn/validation/claim_groups.hpp"
#include "rubdyn/validation/report.hpp"

namespace rubdyn::cli {
namespace {

namespace fs = std::filesystem;
using validation::ClaimGroup;
using validation::ClaimResult;

constexpr int kCheckFailed = 5;

bool contains(const std::vector<std::string>& list, const std::string& item) {
  return std::find(list.begin(), list.end(), item) != list.end();
}

// The groups to run; a name in `only` that is neither a claim nor a group is a usage error.
std::vector<ClaimGroup> selected(const ValidateArgs& args) {
  std::vector<ClaimGroup> all = validation::claim_groups(), out;
  for (const std::string& id : args.only) {
    const bool known = std::any_of(all.begin(), all.end(), [&](const ClaimGroup& g) {
      return g.name == id || contains(g.claim_ids, id);
    });
    if (!known) throw std::invalid_argument(fmt::format("--only: no claim or group \"{}\"", id));
  }
  for (ClaimGroup& g : all) {
    const bool named = args.only.empty() || contains(args.only, g.name) ||
                       std::any_of(g.claim_ids.begin(), g.claim_ids.end(),
                                   [&](const std::string& id) { return contains(args.only, id); });
    if (named && (!args.fast || g.fast)) out.push_back(std::move(g));
  }
  return out;
}

// A group that threw: its claims, failed, with the error as the note.
std::vector<ClaimResult> failed_group(const ClaimGroup& g, const std::string& error) {
  std::vector<ClaimResult> out;
  for (const std::string& id : g.claim_ids) {
    ClaimResult c;
    c.id = id;
    c.figure = g.name;
    c.passed = false;
    c.note = "error: " + error;
    out.push_back(c);
  }
  return out;
}

// Keeps the claims `only` names (all of a named group's).
bool wanted(const ValidateArgs& args, const ClaimGroup& g, const ClaimResult& c) {
  return args.only.empty() || contains(args.only, g.name) || contains(args.only, c.id);
}

}  // namespace

int run_validate(const ValidateArgs& args) {
  const auto start = std::chrono::steady_clock::now();
  const fs::path root(args.root), dir(args.output);
  validation::ValidationInputs inputs{root / "examples",
                                      root / "tests" / "data" / "reference_cases", dir};
  if (!fs::is_directory(inputs.examples / "paper") || !fs::is_directory(inputs.reference_cases))
    throw std::invalid_argument(fmt::format(
        "{} is not the rubdyn source tree (no examples/paper/ or tests/data/reference_cases/); "
        "run from it or pass --root",
        fs::absolute(root).string()));
  const std::vector<ClaimGroup> groups = selected(args);
  // A report is complete only when rewritten; old pictures must not pass for this run's.
  const OutputFolder folder = claim_output_folder(dir);
  fs::remove(dir / "report.md");
  fs::remove_all(dir / "figures");
  const Screen screen(args.screen.quiet);
  screen.print("validating {} claim group(s){} with {} thread(s)\n", groups.size(),
               args.fast ? " (fast subset)" : "", args.jobs);
  std::fflush(stdout);

  std::vector<std::vector<ClaimResult>> results(groups.size());
  std::mutex print;
  run_cases(groups.size(), args.jobs, [&](std::size_t k, const std::function<bool()>&) {
    const ClaimGroup& g = groups[k];
    const auto t0 = std::chrono::steady_clock::now();
    try {
      results[k] = g.run(inputs);
    } catch (const std::exception& e) {
      results[k] = failed_group(g, e.what());
    }
    const double seconds =
        std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
    const std::lock_guard lock(print);
    for (const ClaimResult& c : results[k]) {
      if (!wanted(args, g, c)) continue;
      if (c.passed)
        screen.print("{:<38} {:<15} {:6.1f} s  {}\n", c.id, validation::verdict(c), seconds,
                     c.ours);
      else  // said even with -q
        screen.problem("{:<38} {:<15} {:6.1f} s  {}\n", c.id, validation::verdict(c), seconds,
                       c.note);
    }
    std::fflush(stdout);
    return true;
  });

  std::vector<ClaimResult> claims;
  for (std::size_t k = 0; k < groups.size(); ++k)
    for (ClaimResult& c : results[k])
      if (wanted(args, groups[k], c)) claims.push_back(std::move(c));
  const double wall =
      std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
  std::string command = "rubdyn validate -o " + args.output;
  if (args.fast) command += " --fast";
  for (const std::string& id : args.only) command += " --only " + id;
  validation::write_report(dir, claims, {command, args.fast, wall});
  const auto failed =
      std::count_if(claims.begin(), claims.end(), [](const ClaimResult& c) { return !c.passed; });
  screen.print("{} claims, {} FAILED check(s), {:.1f} s; wrote {}\n", claims.size(), failed, wall,
               (dir / "report.md").string());
  return failed == 0 ? 0 : kCheckFailed;
}

}  // namespace rubdyn::cli
