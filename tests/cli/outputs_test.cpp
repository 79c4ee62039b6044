// What rubdyn promises about its output folders, end to end: a full disk fails cleanly (exit 3,
// the file named, no temporary left, a sweep goes on), a folder in use is refused, temporaries a
// killed run left are removed, and a folder name with an apostrophe still gets its pictures.
#include <fcntl.h>
#include <gtest/gtest.h>
#include <sys/file.h>
#include <unistd.h>

#include "limited_run.hpp"
#include "run_cli.hpp"

#include <cmath>
#include <cstring>
#include <filesystem>
#include <fstream>
#include <nlohmann/json.hpp>
#include <sstream>
#include <string>
#include <vector>

namespace {

namespace fs = std::filesystem;

std::string read_file(const fs::path& p) {
  std::ifstream in(p, std::ios::binary);
  std::ostringstream s;
  s << in.rdbuf();
  return s.str();
}

// Every file under `dir` whose name marks it as a temporary (ours or a gnuplot script/log).
std::vector<std::string> temporaries(const fs::path& dir) {
  std::vector<std::string> out;
  for (const auto& e : fs::recursive_directory_iterator(dir)) {
    const std::string name = e.path().filename().string();
    if (name.ends_with(".rubdyn-tmp") || name.ends_with(".tmp") || name.ends_with(".gp") ||
        name.ends_with(".log"))
      out.push_back(e.path().string());
  }
  return out;
}

class Outputs : public ::testing::Test {
 protected:
  void SetUp() override {
    dir = fs::temp_directory_path() /
          ("rubdyn-outputs-" +
           std::string(::testing::UnitTest::GetInstance()->current_test_info()->name()) + "-" +
           std::to_string(::getpid()));
    fs::remove_all(dir);
    fs::create_directories(dir);
    std::ofstream(dir / "study.toml")
        << "title = \"short run\"\n[model]\nfile = \"" << RUBDYN_EXAMPLES_DIR
        << "/reference_rotor/rotor.toml\"\n[damping]\nmodel = \"structural\"\ng = 0.02\n"
        << "[speed]\nprofile = \"constant\"\nrpm = 4000.0\n[[unbalance]]\nnode = 1\n"
        << "amount = 0.2\n[transient]\nduration = 0.02\ntime_step = 1e-5\n[output]\n"
        << "probes = [1, 3]\nall_dofs = true\n";
  }
  void TearDown() override { fs::remove_all(dir); }
  std::string study() const { return (dir / "study.toml").string(); }
  fs::path dir;
};

TEST_F(Outputs, AFullDiskFailsCleanlyNamingTheFile) {
  // 400 kB holds the CSV tables (~320 kB) but not all_dofs.npy (36 DOFs × 2001 times, 576 kB,
  // held in its 1 MiB buffer until the end of the run). (transient.h5 used to fail the same way
  // in HDF5, which then crashed closing the file a second time.)
  const fs::path out = dir / "out";
  const auto r = rubdyn::test::run_rubdyn_limited({"run", study(), "-q", "-o", out.string()},
                                                  400'000, dir / "log.txt");
  EXPECT_EQ(r.status, 3) << r.output;
  EXPECT_NE(r.output.find("cannot write " + (out / "all_dofs.npy").string()), std::string::npos)
      << r.output;
  EXPECT_TRUE(fs::exists(out / "probes.csv"));
  EXPECT_FALSE(fs::exists(out / "all_dofs.npy"));
  EXPECT_FALSE(fs::exists(out / "summary.json"));  // the folder does not claim to be complete
  EXPECT_TRUE(temporaries(out).empty()) << temporaries(out).front();
  EXPECT_FALSE(fs::exists(out / ".rubdyn.lock"));
}

TEST_F(Outputs, AFullDiskDuringTheRunStopsItAsFailedAndKeepsTheRest) {
  // 0.2 s of all DOFs is 5.8 MB; with files limited to 1.5 MB the stream's second 1 MiB write
  // fails mid-run. The run stops there as failed (exit 4), and the other outputs, with the
  // histories up to that time, are written with the diagnosis (transient.h5 compressed, to fit
  // in the 1.5 MB: 2.2 MB as it is).
  std::string text = read_file(dir / "study.toml");
  text.replace(text.find("duration = 0.02"), 15, "duration = 0.2");
  text += "compression = 4\n";
  std::ofstream(dir / "study.toml") << text;
  const fs::path out = dir / "out";
  const auto r = rubdyn::test::run_rubdyn_limited({"run", study(), "-q", "-o", out.string()},
                                                  1'500'000, dir / "log.txt");
  EXPECT_EQ(r.status, 4) << r.output;
  const auto s = nlohmann::json::parse(read_file(out / "summary.json"));
  EXPECT_EQ(s["status"], "failed");
  EXPECT_NE(s["message"].get<std::string>().find(
                "the all-DOF history could not be recorded: cannot write " +
                (out / "all_dofs.npy").string()),
            std::string::npos)
      << s.dump();
  EXPECT_TRUE(s.contains("all_dofs_error")) << s.dump();
  EXPECT_FALSE(s.contains("all_dofs")) << s.dump();
  // Stopped after the stream's first MiB: about 3640 of the 20001 times.
  const double final_time = s["final_time_s"];
  EXPECT_GT(final_time, 0.02);
  EXPECT_LT(final_time, 0.1);
  EXPECT_TRUE(fs::exists(out / "probes.csv"));
  EXPECT_TRUE(fs::exists(out / "transient.h5"));
  EXPECT_FALSE(fs::exists(out / "all_dofs.npy"));
  EXPECT_TRUE(temporaries(out).empty()) << temporaries(out).front();
}

TEST_F(Outputs, AFullDiskForATableFailsCleanlyToo) {
  // 1 kB: the first table, probes.csv, cannot be written.
  const fs::path out = dir / "out";
  const auto r = rubdyn::test::run_rubdyn_limited({"run", study(), "-q", "-o", out.string()}, 1000,
                                                  dir / "log.txt");
  EXPECT_EQ(r.status, 3) << r.output;
  EXPECT_NE(r.output.find("cannot write " + (out / "probes.csv").string()), std::string::npos)
      << r.output;
  EXPECT_FALSE(fs::exists(out / "probes.csv"));
  EXPECT_TRUE(temporaries(out).empty()) << temporaries(out).front();
}

TEST_F(Outputs, ASweepRecordsACaseWhoseOutputsDoNotFitAsFailedAndGoesOn) {
  // Case 1 keeps its full outputs (all DOFs: its all_dofs.npy is beyond the limit); the
  // sweep's own files are small.
  std::ofstream(dir / "sweep.toml")
      << "title = \"full disk\"\nstudy = \"study.toml\"\n[[parameter]]\npath = \"speed.rpm\"\n"
      << "values = [3000, 4000, 5000]\n[output]\nkeep_histories = [1]\n";
  const fs::path out = dir / "out";
  const auto r = rubdyn::test::run_rubdyn_limited(
      {"sweep", (dir / "sweep.toml").string(), "-q", "-j", "1", "-o", out.string()}, 400'000,
      dir / "log.txt");
  EXPECT_EQ(r.status, 4) << r.output;  // some case failed; the table is complete
  const std::string results = read_file(out / "results.csv");
  std::istringstream lines(results);
  std::string line;
  std::vector<std::string> rows;
  while (std::getline(lines, line))
    if (!line.empty() && std::isdigit(static_cast<unsigned char>(line.front())))
      rows.push_back(line);
  ASSERT_EQ(rows.size(), 3u) << results;
  EXPECT_NE(rows[0].find(",completed,"), std::string::npos) << rows[0];
  EXPECT_NE(rows[1].find(",failed,"), std::string::npos) << rows[1];
  EXPECT_NE(rows[1].find("all_dofs.npy"), std::string::npos) << rows[1];
  EXPECT_NE(rows[2].find(",completed,"), std::string::npos) << rows[2];
  EXPECT_TRUE(fs::exists(out / "summary.json"));
  EXPECT_TRUE(temporaries(out).empty()) << temporaries(out).front();
}

TEST_F(Outputs, AFolderInUseIsRefused) {
  // Another command holds the folder's lock (here: this test): the run is refused at once,
  // before it writes anything, and names the holder.
  const fs::path out = dir / "out";
  fs::create_directories(out);
  const int fd = ::open((out / ".rubdyn.lock").c_str(), O_RDWR | O_CREAT, 0644);
  ASSERT_GE(fd, 0);
  ASSERT_EQ(::flock(fd, LOCK_EX | LOCK_NB), 0);
  ASSERT_EQ(::write(fd, "4242\n", 5), 5);
  const auto refused = rubdyn::test::run_rubdyn("run " + study() + " -q -o " + out.string());
  EXPECT_EQ(refused.status, 3) << refused.output;
  EXPECT_NE(refused.output.find("is in use by another rubdyn command (process 4242)"),
            std::string::npos)
      << refused.output;
  EXPECT_FALSE(fs::exists(out / "probes.csv"));
  const auto modes = rubdyn::test::run_rubdyn("modes " + std::string(RUBDYN_EXAMPLES_DIR) +
                                              "/reference_rotor/rotor.toml -o " + out.string());
  EXPECT_EQ(modes.status, 3) << modes.output;
  EXPECT_FALSE(fs::exists(out / "modes.csv"));
  ::close(fd);  // released: the next run proceeds, and removes the lock file when done
  const auto ok = rubdyn::test::run_rubdyn("run " + study() + " -q -o " + out.string());
  EXPECT_EQ(ok.status, 0) << ok.output;
  EXPECT_FALSE(fs::exists(out / ".rubdyn.lock"));
}

TEST_F(Outputs, TwoRunsIntoOneFolderNeverBothWrite) {
  // Started together, one run writes and the other is refused (or, if the first had already
  // ended, runs after it): never two exit codes 0 with mixed files.
  const fs::path out = dir / "out";
  const auto r = rubdyn::test::run_shell(
      std::string(RUBDYN_CLI) + " run " + study() + " -q -o " + out.string() + " > " +
      (dir / "a.txt").string() + " 2>&1 & a=$!; " + RUBDYN_CLI + " run " + study() + " -q -o " +
      out.string() + " > " + (dir / "b.txt").string() + " 2>&1; b=$?; wait $a; echo \"$? $b\"");
  const std::string a = read_file(dir / "a.txt"), b = read_file(dir / "b.txt");
  const bool refused = r.output == "0 3\n" || r.output == "3 0\n";
  EXPECT_TRUE(refused || r.output == "0 0\n") << r.output << a << b;
  if (refused) {
    EXPECT_NE((a + b).find("is in use by another rubdyn command"), std::string::npos) << a << b;
  }
  const auto s = nlohmann::json::parse(read_file(out / "summary.json"));
  EXPECT_EQ(s["status"], "completed");
}

TEST_F(Outputs, TemporariesAKilledRunLeftAreRemovedAndOnlyThose) {
  const fs::path out = dir / "out";
  fs::create_directories(out / "cases" / "case-0001");
  const fs::path stale = out / ".probes.csv.Ab3dEf9h.rubdyn-tmp";
  const fs::path nested = out / "cases" / "case-0001" / ".orbit.png.zzzzzzzz.rubdyn-tmp";
  for (const fs::path& p : {stale, nested, out / ".keep.rubdyn-tmp", out / "notes.txt"})
    std::ofstream(p) << "x";
  const auto r = rubdyn::test::run_rubdyn("run " + study() + " -q -o " + out.string());
  EXPECT_EQ(r.status, 0) << r.output;
  EXPECT_NE(r.output.find("removed 2 temporary file(s)"), std::string::npos) << r.output;
  EXPECT_FALSE(fs::exists(stale));
  EXPECT_FALSE(fs::exists(nested));
  EXPECT_TRUE(fs::exists(out / ".keep.rubdyn-tmp"));  // not of our pattern
  EXPECT_TRUE(fs::exists(out / "notes.txt"));
}

// A shaft of `nodes` nodes run for 2e7 steps, recording `output`.
std::string huge_study(int nodes, const std::string& output) {
  std::ostringstream text;
  text << "title = \"huge\"\n[model]\n[model.units]\nsystem = \"SI\"\n[[model.material]]\n"
       << "name = \"steel\"\nE = 2.1e11\nnu = 0.3\nrho = 7800.0\n";
  for (int n = 1; n <= nodes; ++n)
    text << "[[model.node]]\nid = " << n << "\nz = " << n * 0.01 << "\n";
  text << "[[model.shaft]]\nnodes = [";
  for (int n = 1; n <= nodes; ++n) text << (n > 1 ? ", " : "") << n;
  text << "]\nmaterial = \"steel\"\nouter_diameter = 0.05\n[[model.support]]\nnode = 1\n"
       << "kxx = 1e8\nkyy = 1e8\nkzz = 1e8\nkrx = 1e8\nkry = 1e8\nkrz = 1e8\n[model.damping]\n"
       << "model = \"none\"\n[speed]\nprofile = \"constant\"\nrpm = 1000\n[transient]\n"
       << "duration = 200.0\ntime_step = 1e-5\n[output]\n"
       << output;
  return text.str();
}

TEST_F(Outputs, ARunTooLargeForTheMemoryIsRefusedBeforeItStarts) {
  // 2e7 recorded times of 201 probes: 2413 values a time, about 1.16 TB of histories in memory.
  // It would have run until the memory ran out; it is refused at once (exit 1), and `check`
  // gives the size.
  std::string probes = "probes = [";
  for (int n = 1; n <= 201; ++n) probes += (n > 1 ? ", " : "") + std::to_string(n);
  std::ofstream(dir / "huge.toml") << huge_study(201, probes + "]\n");
  const fs::path out = dir / "out";
  const auto r =
      rubdyn::test::run_rubdyn("run " + (dir / "huge.toml").string() + " -o " + out.string());
  EXPECT_EQ(r.status, 1) << r.output;
  EXPECT_NE(r.output.find("the run would need about 1.16 TB of memory (1.16 TB of recorded "
                          "histories: 2e+07 times of 2421 values;"),
            std::string::npos)
      << r.output;
  EXPECT_NE(r.output.find("--force runs it anyway"), std::string::npos) << r.output;
  EXPECT_FALSE(fs::exists(out));  // refused before the folder is made
  const auto check = rubdyn::test::run_rubdyn("check " + (dir / "huge.toml").string());
  EXPECT_EQ(check.status, 0) << check.output;
  EXPECT_NE(check.output.find("about 2e+07 recorded times of 2421 values\n  memory: about 1.16 TB"),
            std::string::npos)
      << check.output;
}

TEST_F(Outputs, ASweepWhoseCasesAtOnceCannotFitInMemoryIsRefusedBeforeItStarts) {
  std::string probes = "probes = [";
  for (int n = 1; n <= 201; ++n) probes += (n > 1 ? ", " : "") + std::to_string(n);
  std::ofstream(dir / "huge.toml") << huge_study(201, probes + "]\n");
  std::ofstream(dir / "sweep.toml")
      << "title = \"huge sweep\"\nstudy = \"huge.toml\"\n[[parameter]]\npath = \"speed.rpm\"\n"
      << "values = [1000, 2000, 3000]\n";
  const fs::path out = dir / "out";
  const auto r = rubdyn::test::run_rubdyn("sweep " + (dir / "sweep.toml").string() +
                                          " -q -j 2 -o " + out.string());
  EXPECT_EQ(r.status, 1) << r.output;
  EXPECT_NE(r.output.find("'output': 2 case(s) at once would need about 2.32 TB of memory (case "
                          "0, the largest: 1.16 TB), more than this machine's"),
            std::string::npos)
      << r.output;
  EXPECT_FALSE(fs::exists(out));
}

TEST_F(Outputs, ARunWhoseOutputsCannotFitOnTheDiskIsRefusedBeforeItStarts) {
  // All 12006 DOFs of a 2001-node shaft at 2e7 times stream to all_dofs.npy (1.93 TB): they
  // take little memory (10 GB for the other histories) but more disk than the machines here
  // have.
  std::ofstream(dir / "huge.toml") << huge_study(2001, "probes = [201]\nall_dofs = true\n");
  const fs::path out = dir / "out";
  const auto r =
      rubdyn::test::run_rubdyn("run " + (dir / "huge.toml").string() + " -o " + out.string());
  EXPECT_EQ(r.status, 1) << r.output;
  EXPECT_NE(r.output.find("the output files would take about 1.93 TB (2e+07 recorded times, "
                          "12006 DOFs each in all_dofs.npy), more than the "),
            std::string::npos)
      << r.output;
  EXPECT_FALSE(fs::exists(out));
  const auto check = rubdyn::test::run_rubdyn("check " + (dir / "huge.toml").string());
  EXPECT_NE(check.output.find("about 2e+07 recorded times of 21 values and 12006 DOFs (these to "
                              "all_dofs.npy)"),
            std::string::npos)
      << check.output;
}

TEST_F(Outputs, AllDofsStreamToANumpyFileThatMatchesTheProbes) {
  const fs::path out = dir / "out";
  const auto r = rubdyn::test::run_rubdyn("run " + study() + " -q -o " + out.string());
  ASSERT_EQ(r.status, 0) << r.output;
  const std::string npy = read_file(out / "all_dofs.npy");
  ASSERT_GT(npy.size(), 128u);
  EXPECT_EQ(npy.substr(0, 8), std::string("\x93NUMPY\x01\x00", 8));
  EXPECT_NE(npy.find("{'descr': '<f8', 'fortran_order': False, 'shape': (2001, 36), }"),
            std::string::npos);
  EXPECT_EQ(npy.size(), 128u + 2001u * 36u * 8u);
  // Row 1000, node 1's ux (column 0) and node 3's uy (column 13) against probes.csv.
  const auto value = [&](std::size_t row, std::size_t column) {
    double v;
    std::memcpy(&v, npy.data() + 128 + (row * 36 + column) * 8, 8);
    return v;
  };
  std::istringstream csv(read_file(out / "probes.csv"));
  std::string line;
  for (int k = 0; k <= 1001; ++k) std::getline(csv, line);  // the header and rows 0 … 1000
  std::vector<double> cells;
  std::istringstream row(line);
  for (std::string cell; std::getline(row, cell, ',');) cells.push_back(std::stod(cell));
  // time, speed, node 1 (ux … rz, radial), node 3 (ux, uy, …): 10 significant digits.
  EXPECT_NEAR(value(1000, 0), cells[2], 1e-9 * std::abs(cells[2]));
  EXPECT_NEAR(value(1000, 13), cells[10], 1e-9 * std::abs(cells[10]));
  const auto s = nlohmann::json::parse(read_file(out / "summary.json"));
  EXPECT_EQ(s["all_dofs"]["rows"], 2001);
  EXPECT_EQ(s["all_dofs"]["columns"], 36);
}

TEST_F(Outputs, AnApostropheInTheFolderNameKeepsThePictures) {
  // It used to fail with "gnuplot failed: " and no reason.
  const fs::path out = dir / "it's here";
  const auto r = rubdyn::test::run_rubdyn("run " + study() + " -q -o \"" + out.string() + "\"");
  ASSERT_EQ(r.status, 0) << r.output;
  for (const char* f : {"displacement.png", "orbit.png", "displacement.svg", "orbit.svg"})
    EXPECT_TRUE(fs::exists(out / f)) << f;
  const auto s = nlohmann::json::parse(read_file(out / "summary.json"));
  EXPECT_FALSE(s.contains("pictures_error")) << s.dump();
}

TEST_F(Outputs, AFolderGivenWithATrailingSlashOrRelativeKeepsThePictures) {
  // gnuplot, started before the run in the folder, is handed pictures named "DIR/x" for a
  // folder given as "DIR/": the same folder, however it is spelt.
  for (const std::string& folder : {(dir / "slash").string() + "/", std::string("relative-out")}) {
    const fs::path out = folder.back() == '/' ? fs::path(folder) : fs::current_path() / folder;
    const auto r = rubdyn::test::run_rubdyn("run " + study() + " -q -o " + folder);
    ASSERT_EQ(r.status, 0) << r.output;
    for (const char* f : {"displacement.png", "orbit.png", "displacement.svg", "orbit.svg"})
      EXPECT_TRUE(fs::exists(out / f)) << folder << " " << f;
    const auto s = nlohmann::json::parse(read_file(out / "summary.json"));
    EXPECT_FALSE(s.contains("pictures_error")) << s.dump();
    if (folder.back() != '/') fs::remove_all(out);
  }
}

}  // namespace
