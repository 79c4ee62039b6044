// Benchmarks of the linear analyses (issue goals: reference-rotor Campbell diagram of 21 speeds
// under 10 ms; 10 lowest modes of a 1000-node rotor at 51 speeds under 5 s, memory linear in DOFs).
// Run: build/bench/rubdyn_bench_modal  (peak RSS is reported as a counter, in MiB).
#include <benchmark/benchmark.h>
#include <sys/resource.h>

#include "rubdyn/analysis/campbell.hpp"
#include "rubdyn/core/units.hpp"
#include "rubdyn/elements/rigid_disk.hpp"
#include "rubdyn/elements/spring_damper.hpp"
#include "rubdyn/elements/timoshenko_shaft.hpp"
#include "rubdyn/io/model_reader.hpp"

namespace rubdyn {
namespace {

double peak_rss_mib() {
  rusage usage{};
  getrusage(RUSAGE_SELF, &usage);
  return static_cast<double>(usage.ru_maxrss) / 1024.0;
}

std::vector<double> rpm_range(double hi, int n) {
  std::vector<double> s;
  for (int k = 0; k < n; ++k) s.push_back(rpm_to_rad_s(hi * k / (n - 1)));
  return s;
}

void ReferenceRotorCampbell21Speeds(benchmark::State& state) {
  const RotorModel model =
      read_model_file(std::string(RUBDYN_EXAMPLES_DIR) + "/reference_rotor/rotor.toml");
  CampbellOptions options;
  options.speeds = rpm_range(10000, 21);
  options.modes = 8;
  for (auto _ : state) {
    // The whole analysis: assembly, blocks, eigen-solves, tracking, refined critical speeds.
    const ModalSolver solver(build_linear_system(model), ModalOptions{});
    benchmark::DoNotOptimize(campbell_diagram(solver, options));
  }
}
BENCHMARK(ReferenceRotorCampbell21Speeds)->Unit(benchmark::kMillisecond);

// A long hollow steel shaft (SI) on two bearings with three disks, `nodes` nodes.
RotorModel long_rotor(int nodes) {
  const Material steel{"steel", 211e9, 81.2e9, 7810.0};
  const ShaftSection s{0.2, 0.1};
  const double length = 10.0, h = length / (nodes - 1);
  std::vector<Node> n;
  std::vector<std::shared_ptr<const Element>> e;
  for (int i = 0; i < nodes; ++i) n.push_back({i + 1, i * h});
  const double kappa = cowper_shear_coefficient(s, steel.poisson_ratio());
  for (int i = 0; i + 1 < nodes; ++i)
    e.push_back(std::make_shared<TimoshenkoShaft>(i, i + 1, h, s, steel, kappa));
  for (double at : {0.25, 0.5, 0.75})
    e.push_back(std::make_shared<RigidDisk>(static_cast<Index>(at * (nodes - 1)),
                                            DiskProperties{200.0, 20.0, 10.0}));
  SupportCoefficients bearing;
  bearing.stiffness(0, 0) = bearing.stiffness(1, 1) = 1e8;
  bearing.stiffness(2, 2) = 1e9;
  bearing.stiffness(5, 5) = 1e7;
  bearing.damping(0, 0) = bearing.damping(1, 1) = 1e4;
  e.push_back(std::make_shared<SpringDamper>(0, bearing));
  e.push_back(std::make_shared<SpringDamper>(nodes - 1, bearing));
  return RotorModel("long rotor", UnitSystem::SI, n, e, NoDamping{});
}

void LargeRotorTenModes51Speeds(benchmark::State& state) {
  const int nodes = static_cast<int>(state.range(0));
  const RotorModel model = long_rotor(nodes);
  ModalOptions modal;
  modal.count = 10;
  CampbellOptions options;
  options.speeds = rpm_range(6000, 51);
  options.modes = 10;
  for (auto _ : state) {
    const ModalSolver solver(build_linear_system(model), modal);
    benchmark::DoNotOptimize(campbell_diagram(solver, options));
  }
  state.counters["dofs"] = 6.0 * nodes;
  state.counters["peak_rss_MiB"] = peak_rss_mib();
}
BENCHMARK(LargeRotorTenModes51Speeds)
    ->Arg(250)
    ->Arg(500)
    ->Arg(1000)
    ->Unit(benchmark::kMillisecond)
    ->Iterations(1);

// One `modes` call (assembly, blocks, eigen-solve at 3000 rpm, 12 modes) on a long rotor of
// `nodes` nodes, by each method: where the sparse (shift-invert Arnoldi) solver overtakes the
// dense (QZ) one decides ModalOptions::dense_limit. The lateral block holds 4/6 of the DOFs.
void ModesByMethod(benchmark::State& state) {
  const int nodes = static_cast<int>(state.range(0));
  const RotorModel model = long_rotor(nodes);
  ModalOptions modal;
  modal.method = state.range(1) == 0 ? ModalOptions::Method::Dense : ModalOptions::Method::Sparse;
  for (auto _ : state) {
    const ModalSolver solver(build_linear_system(model), modal);
    benchmark::DoNotOptimize(solver.solve(rpm_to_rad_s(3000)));
  }
  state.counters["lateral_block_dofs"] = 4.0 * nodes;
  state.SetLabel(state.range(1) == 0 ? "dense" : "sparse");
}
BENCHMARK(ModesByMethod)
    ->ArgsProduct({{5, 8, 10, 12, 15, 20, 25, 35, 50, 100}, {0, 1}})
    ->Unit(benchmark::kMillisecond);

// The default method across sizes: its cost should grow with the DOF count, with no cliff.
void ModesAutomatic(benchmark::State& state) {
  const RotorModel model = long_rotor(static_cast<int>(state.range(0)));
  for (auto _ : state) {
    const ModalSolver solver(build_linear_system(model), ModalOptions{});
    benchmark::DoNotOptimize(solver.solve(rpm_to_rad_s(3000)));
  }
  state.counters["dofs"] = 6.0 * static_cast<double>(state.range(0));
}
BENCHMARK(ModesAutomatic)
    ->Arg(10)
    ->Arg(34)
    ->Arg(67)
    ->Arg(100)
    ->Arg(1000)
    ->Arg(10000)  // 60 000 DOFs (performance issue goal: under 2 s)
    ->Unit(benchmark::kMillisecond);

// A 600-DOF rotor's Campbell diagram, 41 speeds, 8 modes (issue goal: under 1 s).
void Campbell600Dofs41Speeds(benchmark::State& state) {
  const RotorModel model = long_rotor(100);
  CampbellOptions options;
  options.speeds = rpm_range(6000, 41);
  options.modes = 8;
  for (auto _ : state) {
    const ModalSolver solver(build_linear_system(model), ModalOptions{});
    benchmark::DoNotOptimize(campbell_diagram(solver, options));
  }
}
BENCHMARK(Campbell600Dofs41Speeds)->Unit(benchmark::kMillisecond)->Iterations(1);

}  // namespace
}  // namespace rubdyn

BENCHMARK_MAIN();
