// Sweep benchmark (studies issue goal): the paper's Fig. 11 sweep — 3 speeds × 20 values of D,
// 1 s blade-out runs of the reference rotor with 16 plowing blades (examples/paper/
// fig11_sweep.toml) — goal under 5 s on 2 cores. Runs the `rubdyn sweep` program itself (reading,
// running, journal, tables, picture) with 1 and with 2 worker threads, and on 2 MPI ranks; the
// speed-up is the ratio of the times in one run of this benchmark, the cost per case the time
// over 60.
#include <benchmark/benchmark.h>

#include <cstdlib>
#include <filesystem>
#include <string>

namespace {

// Runs `launcher` + `rubdyn sweep` of the Fig. 11 sweep with `jobs` threads into a folder named
// by `label`, once per iteration.
void run_fig11_sweep(benchmark::State& state, const std::string& launcher, long jobs,
                     const std::string& label) {
  std::string name = "rubdyn_bench_fig11_";  // built by appending: GCC 12 misreads a + chain
  name += label;
  const std::filesystem::path out = std::filesystem::temp_directory_path() / name;
  std::string command = launcher;
  command += RUBDYN_CLI;
  command += " sweep " RUBDYN_EXAMPLES_DIR "/paper/fig11_sweep.toml -q --restart -j ";
  command += std::to_string(jobs);
  command += " -o ";
  command += out.string();
  command += " > /dev/null";
  for (auto _ : state)
    if (std::system(command.c_str()) != 0) state.SkipWithError("rubdyn sweep failed");
  state.counters["cases"] = 60;
  state.counters["s_per_case"] = benchmark::Counter(
      60, benchmark::Counter::kIsIterationInvariantRate | benchmark::Counter::kInvert);
  std::filesystem::remove_all(out);
}

void Fig11Sweep60Cases(benchmark::State& state) {
  std::string label = "j";
  label += std::to_string(state.range(0));
  run_fig11_sweep(state, "", state.range(0), label);
}
BENCHMARK(Fig11Sweep60Cases)->Arg(1)->Arg(2)->Unit(benchmark::kMillisecond)->UseRealTime();

#ifdef RUBDYN_MPIEXEC
// The same sweep on 2 MPI ranks of 1 thread each: its time against Fig11Sweep60Cases/1 is the
// parallel efficiency across processes (results merged, journal and tables as with threads).
void Fig11Sweep60CasesTwoMpiRanks(benchmark::State& state) {
  run_fig11_sweep(state, RUBDYN_MPIEXEC " --allow-run-as-root --oversubscribe -n 2 ", 1, "mpi2");
}
BENCHMARK(Fig11Sweep60CasesTwoMpiRanks)->Unit(benchmark::kMillisecond)->UseRealTime();
#endif

}  // namespace

BENCHMARK_MAIN();
