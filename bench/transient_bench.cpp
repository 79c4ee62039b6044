// Transient benchmarks (issue goals): the reference rotor at a constant 6000 rpm for 0.5 s with
// h = 1e-5 s (50 000 steps), U = 0.2 lbf·s², 2 % damping — goal under 40 ms; the same run on a
// 1200-DOF rotor — goal under 10 s; and how the cost grows with the DOF count.
#include <benchmark/benchmark.h>

#include "rubdyn/core/units.hpp"
#include "rubdyn/elements/rigid_disk.hpp"
#include "rubdyn/elements/spring_damper.hpp"
#include "rubdyn/elements/timoshenko_shaft.hpp"
#include "rubdyn/io/model_reader.hpp"
#include "rubdyn/study/run.hpp"
#include "rubdyn/validation/reference_models.hpp"

namespace rubdyn {
namespace {

RotorModel reference_rotor_with(DampingSpec damping) {
  const RotorModel m =
      read_model_file(std::string(RUBDYN_EXAMPLES_DIR) + "/reference_rotor/rotor.toml");
  return RotorModel(m.name(), m.units(), m.nodes(), m.elements(), damping);
}

void run_constant_speed(benchmark::State& state, const RotorModel& model) {
  Study study;
  study.model = std::make_shared<const RotorModel>(model);
  study.speed = SpeedProfile::constant(rpm_to_rad_s(6000));
  study.loads.unbalances.push_back({model.node_index(1), 0.2, 0.0, 0.0});
  TransientSettings& s = study.transient;
  s.duration = 0.5;
  s.control.time_step = 1e-5;
  s.probe_nodes = {model.node_index(1)};
  s.record_every = 10;
  const StudySystem system = build(study);  // built once: the benchmark times the transient
  long steps = 0;
  for (auto _ : state) {
    const TransientResult r = run(system, s);
    steps = r.stats.steps;
    benchmark::DoNotOptimize(r.final_state.q.data());
  }
  state.counters["steps"] = static_cast<double>(steps);
  state.counters["us_per_step"] = benchmark::Counter(
      static_cast<double>(steps) * 1e-6,
      benchmark::Counter::kIsIterationInvariantRate | benchmark::Counter::kInvert);
  state.counters["dofs"] = static_cast<double>(model.dof_count());
}

void ReferenceRotor6000rpm50kSteps(benchmark::State& state) {
  run_constant_speed(state, reference_rotor_with(StructuralDamping{0.02, std::nullopt}));
}
BENCHMARK(ReferenceRotor6000rpm50kSteps)->Unit(benchmark::kMillisecond);

void RefinedRotor6000rpm50kSteps(benchmark::State& state) {
  run_constant_speed(state, validation::refined_reference_rotor(static_cast<int>(state.range(0))));
}
BENCHMARK(RefinedRotor6000rpm50kSteps)
    ->Arg(20)
    ->Arg(50)
    ->Arg(199)
    ->Unit(benchmark::kMillisecond)
    ->Iterations(1);

}  // namespace
}  // namespace rubdyn

BENCHMARK_MAIN();
