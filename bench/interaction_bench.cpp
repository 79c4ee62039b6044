// Rub benchmarks (interaction issue goals), on the committed paper studies:
// - 1 s blade-out of the reference rotor at 9000 rpm with 16 plowing blades
//   (examples/paper/fig11_plowing_base.toml) — goal under 50 ms;
// - constant 6000 rpm, 0.5 s, h = 1e-5 s, radial gap of 0.2 in, k = 5e5 lbf/in, μ = 0.1
//   (examples/paper/fig7_radial_gap_6000rpm.toml, run to the end without its displacement
//   limit) — goal under 75 ms;
// - a 6000 rpm blade-out of the reference rotor's fan, 16 blades rubbing a flexible casing ring
//   of 64 beams through a wearing rub strip, with a fused front bearing
//   (examples/wearing_casing/blade_out.toml), over 0.1 s and 1 s — goal under 0.5 s for 1 s.
// Each reports µs per step and Newton iterations (linear solves) per step.
#include <benchmark/benchmark.h>

#include "rubdyn/io/study_reader.hpp"
#include "rubdyn/study/run.hpp"

namespace rubdyn {
namespace {

void run_study(benchmark::State& state, const std::string& file, double time_step,
               double duration = 0) {
  Study study = read_study_file(std::string(RUBDYN_EXAMPLES_DIR) + "/" + file);
  study.transient.displacement_limit = 0;  // the whole run, as the goal states it
  if (time_step > 0) study.transient.control.time_step = time_step;
  if (duration > 0) study.transient.duration = duration;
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
  run_study(state, "paper/fig11_plowing_base.toml", static_cast<double>(state.range(0)) * 1e-6);
}
BENCHMARK(Plowing16Blades9000rpm1s)
    ->Arg(100)
    ->Arg(50)
    ->Arg(20)
    ->Arg(10)
    ->Unit(benchmark::kMillisecond);

void RadialGapFriction6000rpm50kSteps(benchmark::State& state) {
  run_study(state, "paper/fig7_radial_gap_6000rpm.toml", 0);
}
BENCHMARK(RadialGapFriction6000rpm50kSteps)->Unit(benchmark::kMillisecond);

// The argument is the duration in ms (h = 20 µs: 5000 and 50 000 steps).
void WearingCasing16Blades64Nodes(benchmark::State& state) {
  run_study(state, "wearing_casing/blade_out.toml", 0, static_cast<double>(state.range(0)) * 1e-3);
}
BENCHMARK(WearingCasing16Blades64Nodes)
    ->Arg(100)
    ->Arg(1000)
    ->Iterations(1)
    ->Unit(benchmark::kMillisecond);

}  // namespace
}  // namespace rubdyn

BENCHMARK_MAIN();
