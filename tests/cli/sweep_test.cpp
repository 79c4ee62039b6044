// `rubdyn sweep` end to end on a small, fast sweep of the reference rotor (0.04 s runs, a radial
// gap, six cases): every case is recorded, results do not depend on the thread or rank count, a
// killed sweep resumes without rerunning finished cases, failures are recorded and bad input
// stops the sweep before any case runs.
#include <gtest/gtest.h>
#include <unistd.h>

#include "run_cli.hpp"

#include <algorithm>
#include <array>
#include <filesystem>
#include <fstream>
#include <nlohmann/json.hpp>
#include <sstream>

namespace {

namespace fs = std::filesystem;

using rubdyn::test::run_shell;

std::string read_file(const fs::path& p) {
  std::ifstream in(p, std::ios::binary);
  std::ostringstream s;
  s << in.rdbuf();
  return s.str();
}

// The data rows of a results table or journal (comment lines and the header left out).
std::vector<std::string> rows(const fs::path& table) {
  std::vector<std::string> out;
  std::istringstream in(read_file(table));
  std::string line;
  bool header = false;
  while (std::getline(in, line)) {
    if (line.starts_with("#")) continue;
    if (!header) {
      header = true;
      continue;
    }
    out.push_back(line);
  }
  return out;
}

// The field at `index` (fields before the quoted message hold no commas).
std::string field(const std::string& row, std::size_t index) {
  std::size_t start = 0;
  for (std::size_t i = 0; i < index; ++i) start = row.find(',', start) + 1;
  return row.substr(start, row.find(',', start) - start);
}

// A row without its wall-time field: what must not depend on threads, ranks or restarts.
// Columns: case, 2 parameters, status, 11 metrics (wall_time is the last), message.
constexpr std::size_t kWallTime = 1 + 2 + 1 + 10;
std::string without_wall_time(const std::string& row) {
  std::size_t start = 0;
  for (std::size_t i = 0; i < kWallTime; ++i) start = row.find(',', start) + 1;
  return row.substr(0, start) + row.substr(row.find(',', start) + 1);
}
std::vector<std::string> comparable(const fs::path& table) {
  std::vector<std::string> out;
  for (const std::string& r : rows(table)) out.push_back(without_wall_time(r));
  return out;
}

// A shell command that starts `rubdyn ARGUMENTS` in the background, waits until `journal` has
// `count` rows (at most 10 s), sends it SIG`signal` and waits for it: its status is rubdyn's.
std::string signal_after_rows(const std::string& arguments, const fs::path& journal, int count,
                              const std::string& signal) {
  return std::string(RUBDYN_CLI) + " " + arguments + " 2>&1 & pid=$!; for i in $(seq 1 1000); do " +
         "n=$(grep -c '^[0-9]' " + journal.string() + " 2>/dev/null); [ \"${n:-0}\" -ge " +
         std::to_string(count) + " ] && break; sleep 0.01; done; kill -" + signal +
         " $pid; wait $pid";
}

class SweepCommand : public ::testing::Test {
 protected:
  void SetUp() override {
    dir = fs::temp_directory_path() /
          ("rubdyn-sweep-" +
           std::string(::testing::UnitTest::GetInstance()->current_test_info()->name()) + "-" +
           std::to_string(::getpid()));
    fs::remove_all(dir);
    fs::create_directories(dir);
    std::ofstream(dir / "base.toml")
        << "title = \"short rub\"\n[model]\nfile = \"" << RUBDYN_EXAMPLES_DIR
        << "/reference_rotor/rotor.toml\"\n[damping]\nmodel = \"structural\"\ng = 0.02\n"
        << "[speed]\nprofile = \"constant\"\nrpm = 4000.0\n[[unbalance]]\nnode = 1\n"
        << "amount = 0.2\n[[interaction]]\ntype = \"radial_gap\"\nname = \"casing\"\nnode = 1\n"
        << "clearance = 0.2\nstiffness = 5e5\n[transient]\nduration = 0.04\ntime_step = 1e-5\n"
        << "[output]\nprobes = [1]\nevery = 5\ndisplacement_limit = 20.0\n";
  }
  void TearDown() override { fs::remove_all(dir); }

  // Six cases: `path` (two values) x speed, a plot with one curve per value of `path`, and
  // case 4's full outputs kept.
  fs::path sweep(const std::string& path = "interaction.stiffness",
                 const std::string& values = "[1e5, 1e6]") {
    const fs::path p = dir / "sweep.toml";
    std::ofstream(p) << "title = \"test sweep\"\nstudy = \"base.toml\"\n[[parameter]]\npath = \""
                     << path << "\"\nvalues = " << values << "\n"
                     << "[[parameter]]\npath = \"speed.rpm\"\nvalues = [3000, 5000, 7000]\n"
                     << "[output]\nkeep_histories = [4]\n[[plot]]\nx = \"speed.rpm\"\n"
                     << "y = \"max_radial_displacement\"\ncurves = \"" << path << "\"\n";
    return p;
  }
  std::string run(const std::string& arguments) {
    return "sweep " + (dir / "sweep.toml").string() + " " + arguments;
  }
  fs::path dir;
};

TEST_F(SweepCommand, RecordsEveryCaseAndWritesTheTables) {
  sweep();
  const auto r = rubdyn::test::run_rubdyn(run("-j 2 -q -o " + (dir / "out").string()));
  ASSERT_EQ(r.status, 0) << r.output;
  const std::vector<std::string> table = rows(dir / "out" / "results.csv");
  ASSERT_EQ(table.size(), 6u);
  for (std::size_t c = 0; c < 6; ++c) {
    EXPECT_EQ(field(table[c], 0), std::to_string(c));  // sorted by case id
    EXPECT_EQ(field(table[c], 3), "completed");
    EXPECT_GT(std::stod(field(table[c], 4)), 0.0);  // max radial displacement
  }
  EXPECT_EQ(field(table[4], 1), "1000000");
  EXPECT_EQ(field(table[4], 2), "5000");
  EXPECT_EQ(rows(dir / "out" / "cases.csv").size(), 6u);
  EXPECT_NE(read_file(dir / "out" / "results.csv").find("max_radial_displacement in"),
            std::string::npos);
  for (const char* f : {"results.h5", "summary.json", "max_radial_displacement-vs-speed_rpm.png",
                        "max_radial_displacement-vs-speed_rpm.svg", "cases/case-0004/summary.json",
                        "cases/case-0004/transient.h5"})
    EXPECT_TRUE(fs::exists(dir / "out" / f)) << f;
  EXPECT_FALSE(fs::exists(dir / "out" / "cases" / "case-0003"));
  const std::string h5 = read_file(dir / "out" / "results.h5");
  EXPECT_EQ(h5.substr(1, 3), "HDF");
  const auto summary = nlohmann::json::parse(read_file(dir / "out" / "summary.json"));
  EXPECT_EQ(summary["cases"], 6);
  EXPECT_EQ(summary["completed"], 6);
  EXPECT_EQ(summary["units"]["max_contact_force"], "lbf");
}

TEST_F(SweepCommand, ResultsDoNotDependOnTheThreadCount) {
  sweep();
  ASSERT_EQ(rubdyn::test::run_rubdyn(run("-j 1 -q -o " + (dir / "one").string())).status, 0);
  ASSERT_EQ(rubdyn::test::run_rubdyn(run("-j 2 -q -o " + (dir / "two").string())).status, 0);
  const auto one = comparable(dir / "one" / "results.csv");
  EXPECT_EQ(one.size(), 6u);
  EXPECT_EQ(one, comparable(dir / "two" / "results.csv"));  // bit for bit, as text
}

TEST_F(SweepCommand, AKilledSweepResumesWithoutRerunningFinishedCases) {
  sweep();
  const fs::path out = dir / "out", journal = out / "results.csv";
  // Start it, kill it (SIGKILL: nothing can be tidied up) once two cases are in the journal.
  const auto killed =
      run_shell(signal_after_rows(run("-j 1 -q -o " + out.string()), journal, 2, "KILL"));
  EXPECT_EQ(killed.status, 128 + 9) << killed.output;
  const std::vector<std::string> before = rows(journal);
  ASSERT_GE(before.size(), 2u);
  ASSERT_LT(before.size(), 6u) << "the sweep ended before it was killed";
  EXPECT_FALSE(fs::exists(out / "summary.json"));
  // A crash in the middle of a write leaves an unfinished line: it must be dropped.
  std::ofstream(journal, std::ios::app) << "5,1000000,7000,compl";

  const auto resumed = rubdyn::test::run_rubdyn(run("-j 2 -o " + out.string()));
  ASSERT_EQ(resumed.status, 0) << resumed.output;
  EXPECT_NE(resumed.output.find("dropped an unfinished last line"), std::string::npos)
      << resumed.output;
  EXPECT_NE(resumed.output.find(std::to_string(before.size()) + " recorded before, " +
                                std::to_string(6 - before.size()) + " to run"),
            std::string::npos)
      << resumed.output;
  const std::vector<std::string> after = rows(journal);
  ASSERT_EQ(after.size(), 6u);
  // The cases finished before were not run again: their rows, wall time included, are unchanged.
  for (const std::string& row : before)
    EXPECT_NE(std::find(after.begin(), after.end(), row), after.end()) << row;

  ASSERT_EQ(rubdyn::test::run_rubdyn(run("-j 2 -q -o " + (dir / "whole").string())).status, 0);
  EXPECT_EQ(comparable(journal), comparable(dir / "whole" / "results.csv"));
}

TEST_F(SweepCommand, CtrlCKeepsTheJournalAndExitsWith130) {
  sweep();
  const fs::path out = dir / "out", journal = out / "results.csv";
  const auto r = run_shell(signal_after_rows(run("-j 1 -q -o " + out.string()), journal, 1, "INT"));
  EXPECT_EQ(r.status, 130) << r.output;
  EXPECT_NE(r.output.find("interrupted:"), std::string::npos) << r.output;
  EXPECT_GE(rows(journal).size(), 1u);
  EXPECT_FALSE(fs::exists(out / "summary.json"));
}

TEST_F(SweepCommand, ADivergedCaseIsRecordedAndTheSweepGoesOn) {
  // A displacement limit of 1e-3 in stops the run at once: those three cases diverge.
  sweep("output.displacement_limit", "[1e-3, 20]");
  const auto r = rubdyn::test::run_rubdyn(run("-j 2 -q -o " + (dir / "out").string()));
  EXPECT_EQ(r.status, 4) << r.output;
  const std::vector<std::string> table = rows(dir / "out" / "results.csv");
  ASSERT_EQ(table.size(), 6u);
  for (std::size_t c = 0; c < 6; ++c) {
    EXPECT_EQ(field(table[c], 3), c < 3 ? "diverged" : "completed") << table[c];
    if (c < 3) {
      EXPECT_NE(table[c].find("beyond the limit"), std::string::npos) << table[c];
    }
  }
  const auto summary = nlohmann::json::parse(read_file(dir / "out" / "summary.json"));
  EXPECT_EQ(summary["diverged"], 3);
  EXPECT_EQ(summary["not_completed"].size(), 3u);
}

TEST_F(SweepCommand, ABadPathFailsBeforeAnyCaseRuns) {
  sweep("damping.gg", "[0.01, 0.02]");
  const auto r = rubdyn::test::run_rubdyn(run("-q -o " + (dir / "out").string()));
  EXPECT_EQ(r.status, 1) << r.output;
  EXPECT_NE(r.output.find("sweep.toml:4:8: parameter \"damping.gg\" (case 0, value 0.01): "),
            std::string::npos)
      << r.output;
  EXPECT_NE(r.output.find("'damping.gg': unknown key"), std::string::npos) << r.output;
  EXPECT_FALSE(fs::exists(dir / "out"));
}

TEST_F(SweepCommand, AChangedSweepIsRefusedUnlessRestarted) {
  sweep();
  const std::string out = " -q -o " + (dir / "out").string();
  ASSERT_EQ(rubdyn::test::run_rubdyn(run("-j 2" + out)).status, 0);
  const std::string summary = read_file(dir / "out" / "summary.json");
  sweep("interaction.stiffness", "[2e5, 1e6]");
  const auto refused = rubdyn::test::run_rubdyn(run("-j 2" + out));
  EXPECT_EQ(refused.status, 1) << refused.output;
  EXPECT_NE(refused.output.find("belong to another sweep definition"), std::string::npos)
      << refused.output;
  // The refusal leaves the earlier sweep complete: its summary.json was deleted before.
  EXPECT_EQ(read_file(dir / "out" / "summary.json"), summary);
  const auto restarted = rubdyn::test::run_rubdyn(run("-j 2 --restart" + out));
  EXPECT_EQ(restarted.status, 0) << restarted.output;
  EXPECT_EQ(field(rows(dir / "out" / "results.csv")[0], 1), "200000");
}

TEST_F(SweepCommand, CheckValidatesEveryCase) {
  sweep();
  const auto ok = rubdyn::test::run_rubdyn("check " + (dir / "sweep.toml").string());
  EXPECT_EQ(ok.status, 0) << ok.output;
  EXPECT_NE(ok.output.find("valid sweep"), std::string::npos) << ok.output;
  EXPECT_NE(ok.output.find("6 cases (combine = \"grid\")"), std::string::npos) << ok.output;
  sweep("interaction[2].stiffness", "[1e5, 1e6]");
  const auto bad = rubdyn::test::run_rubdyn("check " + (dir / "sweep.toml").string());
  EXPECT_EQ(bad.status, 1) << bad.output;
  EXPECT_NE(bad.output.find("'interaction' has 1 entries, not 2"), std::string::npos) << bad.output;
}

TEST_F(SweepCommand, TwoMpiRanksGiveTheSameTableAsOneThread) {
#ifndef RUBDYN_MPIEXEC
  GTEST_SKIP() << "CMake found no mpiexec";
#else
  sweep();
  ASSERT_EQ(rubdyn::test::run_rubdyn(run("-j 1 -q -o " + (dir / "one").string())).status, 0);
  const auto mpi =
      run_shell(std::string(RUBDYN_MPIEXEC) + " --allow-run-as-root --oversubscribe -n 2 " +
                RUBDYN_CLI + " " + run("-o " + (dir / "mpi").string()));
  ASSERT_EQ(mpi.status, 0) << mpi.output;
  EXPECT_NE(mpi.output.find("on 2 rank(s) x 1 thread(s)"), std::string::npos) << mpi.output;
  EXPECT_EQ(comparable(dir / "one" / "results.csv"), comparable(dir / "mpi" / "results.csv"));
  EXPECT_FALSE(fs::exists(dir / "mpi" / "results.rank-0.csv"));  // merged into results.csv
  EXPECT_FALSE(fs::exists(dir / "mpi" / "results.rank-1.csv"));
  EXPECT_TRUE(fs::exists(dir / "mpi" / "summary.json"));
  // The two ranks shared the six cases by claiming them; the claims are gone at the end.
  const auto summary = nlohmann::json::parse(read_file(dir / "mpi" / "summary.json"));
  ASSERT_EQ(summary["cases_per_rank"].size(), 2u) << summary.dump();
  EXPECT_EQ(summary["cases_per_rank"][0].get<long>() + summary["cases_per_rank"][1].get<long>(), 6)
      << summary.dump();
  EXPECT_FALSE(fs::exists(dir / "mpi" / ".claims"));

  // Resuming under another process count: keep three rows of the one-process journal, then let
  // two ranks run the other three.
  const fs::path journal = dir / "one" / "results.csv";
  const std::string text = read_file(journal);
  std::size_t cut = 0;
  for (int line = 0; line < 3 + 3; ++line) cut = text.find('\n', cut) + 1;  // 3 header lines
  std::ofstream(journal, std::ios::trunc) << text.substr(0, cut);
  const auto resumed =
      run_shell(std::string(RUBDYN_MPIEXEC) + " --allow-run-as-root --oversubscribe -n 2 " +
                RUBDYN_CLI + " " + run("-o " + (dir / "one").string()));
  ASSERT_EQ(resumed.status, 0) << resumed.output;
  EXPECT_NE(resumed.output.find("3 recorded before, 3 to run on 2 rank(s)"), std::string::npos)
      << resumed.output;
  EXPECT_EQ(comparable(journal), comparable(dir / "mpi" / "results.csv"));
#endif
}

}  // namespace

TEST_F(SweepCommand, NoPicturesWritesTheTablesAndNoPictureAnywhere) {
  sweep();
  const auto r = rubdyn::test::run_rubdyn(run("-j 2 --no-pictures -o " + (dir / "out").string()));
  ASSERT_EQ(r.status, 0) << r.output;
  EXPECT_EQ(rows(dir / "out" / "results.csv").size(), 6u);
  EXPECT_TRUE(fs::exists(dir / "out" / "cases" / "case-0004" / "probes.csv"));
  for (const auto& entry : fs::recursive_directory_iterator(dir / "out"))
    EXPECT_TRUE(entry.path().extension() != ".png" && entry.path().extension() != ".svg")
        << entry.path();
  const auto summary = nlohmann::json::parse(read_file(dir / "out" / "summary.json"));
  EXPECT_TRUE(summary.contains("pictures")) << summary.dump();
}
