// Transient benchmarks (issue goals): the reference rotor at a constant 6000 rpm for 0.5 s with
// h = 1e-5 s (50 000 steps), U = 0.2 lbf·s², 2 % damping — goal under 40 ms; the same run on a
// 1200-DOF rotor — goal under 10 s; how the cost grows with the DOF count; a rub on 1200- and
// 6000-DOF rotors; and the blade-out with a free spin against the same run with its speed
// prescribed — goal under 1.3×.
#include <benchmark/benchmark.h>

#include "rubdyn/core/units.hpp"
#include "rubdyn/elements/rigid_disk.hpp"
#include "rubdyn/elements/spring_damper.hpp"
#include "rubdyn/elements/timoshenko_shaft.hpp"
#include "rubdyn/io/model_reader.hpp"
#include "rubdyn/io/study_reader.hpp"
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

// A rub on a large model (performance issue, large models): a radial gap at the fan (0.2 in,
// 5e5 lbf/in) at 6000 rpm on the reference rotor refined to `elements` shaft elements
// (6·(elements + 1) DOFs, sparse path) at h = 1e-5 s, integrated whole (modes = 0; `low_rank`:
// the contact's update of the sparse factorisation, or J factorised whole at every rubbing
// Newton iteration) or by the Craig–Bampton reduction with `modes` interior modes (the time
// includes building it). The peak counter compares the reduced runs with the full one.
void radial_gap_rub(benchmark::State& state, const char* study_file, int elements, bool low_rank,
                    int modes, double duration) {
  Study study = read_study_file(std::string(RUBDYN_EXAMPLES_DIR) + "/paper/" + study_file);
  study.model = std::make_shared<const RotorModel>(validation::refined_reference_rotor(elements));
  study.damping.reset();
  study.transient.duration = duration;
  study.transient.control.low_rank_updates = low_rank;
  study.transient.reduced_modes = modes;
  const StudySystem system = build(study);
  long steps = 0, factorizations = 0;
  double peak = 0;
  for (auto _ : state) {
    const TransientResult r = run(system, study.transient);
    if (r.status != TransientResult::Status::Completed) state.SkipWithError(r.message.c_str());
    steps = r.stats.steps;
    factorizations = r.stats.factorizations;
    peak = r.probe_displacement[0].leftCols(2).rowwise().norm().maxCoeff();
    benchmark::DoNotOptimize(r.final_state.q.data());
  }
  state.counters["peak_in"] = peak;
  state.counters["dofs"] = static_cast<double>(study.model->dof_count());
  state.counters["factorizations"] = static_cast<double>(factorizations);
  state.counters["us_per_step"] = benchmark::Counter(
      static_cast<double>(steps) * 1e-6,
      benchmark::Counter::kIsIterationInvariantRate | benchmark::Counter::kInvert);
}

// With the friction of Figs. 7-8 (mu = 0.1), 50 ms: arguments elements, low_rank, modes.
void RefinedRotorRadialGapRub(benchmark::State& state) {
  radial_gap_rub(state, "fig7_radial_gap_6000rpm.toml", static_cast<int>(state.range(0)),
                 state.range(1) != 0, static_cast<int>(state.range(2)), 0.05);
}
BENCHMARK(RefinedRotorRadialGapRub)
    ->Args({199, 1, 0})
    ->Args({199, 0, 0})
    ->Args({199, 1, 20})
    ->Args({199, 1, 40})
    ->Args({999, 1, 0})
    ->Args({999, 0, 0})
    ->Args({999, 1, 20})
    ->Args({999, 1, 40})
    ->Unit(benchmark::kMillisecond)
    ->Iterations(1);

// The goal: 1 s of rub on the 6000-DOF rotor (Fig. 6's gap without friction: with
// mu = 0.1 the whirl grows past 20 in at 0.126 s, full and reduced alike), whole (about 24 s)
// and reduced to 20 modes; argument: modes.
void BladeOut6000DofsRub1s(benchmark::State& state) {
  radial_gap_rub(state, "fig6_radial_gap_6000rpm.toml", 999, true, static_cast<int>(state.range(0)),
                 1.0);
}
BENCHMARK(BladeOut6000DofsRub1s)->Arg(20)->Arg(0)->Unit(benchmark::kMillisecond)->Iterations(1);

// The free-spin blade-out example for 0.5 s, and the same study with the speed prescribed as a
// table through the free run's own Ω(t) (every 10 ms): the same speeds, contacts and steps, so
// the ratio is the cost of integrating the spin.
Study free_spin_blade_out() {
  Study study =
      read_study_file(std::string(RUBDYN_EXAMPLES_DIR) + "/blade_out/free_spin_6000rpm.toml");
  study.transient.duration = 0.5;
  return study;
}

Study prescribed_like(const Study& free) {
  const TransientResult r = run(free);
  std::vector<double> times, speeds;
  for (std::size_t k = 0; k < r.time.size(); k += 100) {
    times.push_back(r.time[k]);
    speeds.push_back(r.speed[k]);
  }
  if (times.back() < r.time.back()) {
    times.push_back(r.time.back());
    speeds.push_back(r.speed.back());
  }
  Study prescribed = free;
  prescribed.free_spin.reset();
  prescribed.speed = SpeedProfile::table(times, speeds);
  return prescribed;
}

void run_study(benchmark::State& state, const Study& study) {
  const StudySystem system = build(study);
  long steps = 0, iterations = 0;
  for (auto _ : state) {
    const TransientResult r = run(system, study.transient);
    steps = r.stats.steps;
    iterations = r.stats.newton_iterations;
    benchmark::DoNotOptimize(r.final_state.q.data());
  }
  state.counters["steps"] = static_cast<double>(steps);
  state.counters["newton_per_step"] = static_cast<double>(iterations) / static_cast<double>(steps);
}

void BladeOutFreeSpin(benchmark::State& state) { run_study(state, free_spin_blade_out()); }
BENCHMARK(BladeOutFreeSpin)->Unit(benchmark::kMillisecond);

void BladeOutPrescribedSpeed(benchmark::State& state) {
  run_study(state, prescribed_like(free_spin_blade_out()));
}
BENCHMARK(BladeOutPrescribedSpeed)->Unit(benchmark::kMillisecond);

}  // namespace
}  // namespace rubdyn

BENCHMARK_MAIN();
