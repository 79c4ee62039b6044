// Rub benchmarks (interaction issue goals), on the committed paper studies:
// - 1 s blade-out of the reference rotor at 9000 rpm with 16 plowing blades
//   (examples/paper/fig11_plowing_base.toml) — goal under 50 ms;
// - constant 6000 rpm, 0.5 s, h = 1e-5 s, radial gap of 0.2 in, k = 5e5 lbf/in, μ = 0.1
//   (examples/paper/fig7_radial_gap_6000rpm.toml, run to the end without its displacement
//   limit) — goal under 75 ms.
// Each reports µs per step and Newton iterations (linear solves) per step.
#include <benchmark/benchmark.h>

#include "rubdyn/io/study_reader.hpp"
#include "rubdyn/study/run.hpp"

namespace rubdyn {
namespace {

void run_study(benchmark::State& state, const std::string& file, double time_step) {
  Study study = read_study_file(std::string(RUBDYN_EXAMPLES_DIR) + "/paper/" + file);
  study.transient.displacement_limit = 0;  // the whole run, as the goal states it
  if (time_step > 0) study.transient.control.time_step = time_step;
  const StudySystem system = build(study);  // built once: the benchmark times the transient
  TransientResult r;
  for (auto _ : state) {
    r = run(system, study.transient);
    benchmark::DoNotOptimize(r.final_state.q.data());
  }
  const auto steps = static_cast<double>(r.stats.steps);
  state.counters["steps"] = steps;
  state.counters["us_per_step"] = benchmark::Counter(
      steps * 1e-6, benchmark::Counter::kIsIterationInvariantRate | benchmark::Counter::kInvert);
  state.counters["newton_per_step"] = static_cast<double>(r.stats.newton_iterations) / steps;
  state.counters["active_dofs"] = static_cast<double>(system.transient->size());
  if (r.status != TransientResult::Status::Completed) state.SkipWithError(r.message.c_str());
}

// Fig. 11's 16-blade plowing run at steps of 100, 50 (the study's: the maximum displacement is
// within 0.05 % of h = 10 µs), 20 and 10 µs.
void Plowing16Blades9000rpm1s(benchmark::State& state) {
  run_study(state, "fig11_plowing_base.toml", static_cast<double>(state.range(0)) * 1e-6);
}
BENCHMARK(Plowing16Blades9000rpm1s)
    ->Arg(100)
    ->Arg(50)
    ->Arg(20)
    ->Arg(10)
    ->Unit(benchmark::kMillisecond);

void RadialGapFriction6000rpm50kSteps(benchmark::State& state) {
  run_study(state, "fig7_radial_gap_6000rpm.toml", 0);
}
BENCHMARK(RadialGapFriction6000rpm50kSteps)->Unit(benchmark::kMillisecond);

}  // namespace
}  // namespace rubdyn

BENCHMARK_MAIN();
