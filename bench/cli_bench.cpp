// The whole command (performance issue goals): `rubdyn run` of the README's blade-out (the
// reference rotor's spin-down from 6000 rpm in 1 s, 50 000 steps, 10 001 recorded times) as a
// user runs it — start, reading, the run, CSV tables, transient.h5, summary and pictures — with
// pictures (goal under 0.25 s), without (goal under 0.12 s), and with transient.h5 compressed
// at deflate level 4 (the cost of asking for compression). The program is started directly
// (posix_spawn), its output thrown away.
#include <benchmark/benchmark.h>
#include <fcntl.h>
#include <spawn.h>
#include <sys/wait.h>
#include <unistd.h>

#include <filesystem>
#include <fstream>
#include <sstream>
#include <string>
#include <vector>

namespace {

namespace fs = std::filesystem;

int run_program(std::vector<std::string> args) {
  std::vector<char*> argv;
  for (std::string& a : args) argv.push_back(a.data());
  argv.push_back(nullptr);
  posix_spawn_file_actions_t files;
  posix_spawn_file_actions_init(&files);
  posix_spawn_file_actions_addopen(&files, STDOUT_FILENO, "/dev/null", O_WRONLY, 0);
  posix_spawn_file_actions_addopen(&files, STDERR_FILENO, "/dev/null", O_WRONLY, 0);
  pid_t pid = 0;
  const int spawned = posix_spawn(&pid, argv[0], &files, nullptr, argv.data(), environ);
  posix_spawn_file_actions_destroy(&files);
  if (spawned != 0) return -1;
  int status = 0;
  while (waitpid(pid, &status, 0) < 0) {
  }
  return WIFEXITED(status) ? WEXITSTATUS(status) : -1;
}

// The README's blade-out study, copied with its model path made absolute and `extra` appended
// to its [output] table (the table comes last in the file).
fs::path study_with(const std::string& extra) {
  const fs::path source = fs::path(RUBDYN_EXAMPLES_DIR) / "blade_out" / "spin_down_6000rpm.toml";
  std::stringstream text;
  text << std::ifstream(source).rdbuf();
  std::string toml = text.str();
  const std::string relative = "\"../reference_rotor/rotor.toml\"";
  std::string absolute = "\"";
  absolute += (fs::path(RUBDYN_EXAMPLES_DIR) / "reference_rotor" / "rotor.toml").string();
  absolute += '"';
  toml.replace(toml.find(relative), relative.size(), absolute);
  std::string name = "rubdyn_bench_cli_";
  name += std::to_string(std::hash<std::string>{}(extra));
  name += ".toml";
  const fs::path copy = fs::temp_directory_path() / name;
  std::ofstream(copy) << toml << extra;
  return copy;
}

void run_command(benchmark::State& state, const std::string& extra,
                 std::vector<std::string> flags) {
  const fs::path study = study_with(extra);
  const fs::path out = fs::temp_directory_path() / (study.stem().string() + "-out");
  std::vector<std::string> args = {RUBDYN_CLI, "run", study.string(), "-q",
                                   "--force",  "-o",  out.string()};
  args.insert(args.end(), flags.begin(), flags.end());
  for (auto _ : state)
    if (run_program(args) != 0) state.SkipWithError("rubdyn run failed");
  fs::remove_all(out);
  fs::remove(study);
}

void ReadmeBladeOutRun(benchmark::State& state) { run_command(state, "", {}); }
void ReadmeBladeOutRunNoPictures(benchmark::State& state) {
  run_command(state, "", {"--no-pictures"});
}
void ReadmeBladeOutRunNoPicturesCompressed(benchmark::State& state) {
  run_command(state, "compression = 4\n", {"--no-pictures"});
}
BENCHMARK(ReadmeBladeOutRun)->Unit(benchmark::kMillisecond)->UseRealTime()->MinTime(2.0);
BENCHMARK(ReadmeBladeOutRunNoPictures)->Unit(benchmark::kMillisecond)->UseRealTime()->MinTime(2.0);
BENCHMARK(ReadmeBladeOutRunNoPicturesCompressed)
    ->Unit(benchmark::kMillisecond)
    ->UseRealTime()
    ->MinTime(2.0);

}  // namespace

BENCHMARK_MAIN();
