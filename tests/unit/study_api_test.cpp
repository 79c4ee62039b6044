// The library's front door (study/): a Study is a plain value that code can read, edit and run;
// its numbers by key path mean what the same key paths mean in a study file; sweeps of a study
// held in code agree with sweeps of the file; the case runner runs, stops and reports errors.
#include <gtest/gtest.h>

#include <atomic>
#include <cmath>
#include <stdexcept>

#include "rubdyn/core/error.hpp"
#include "rubdyn/io/study_reader.hpp"
#include "rubdyn/io/sweep_reader.hpp"
#include "rubdyn/io/sweep_studies.hpp"
#include "rubdyn/study/analyses.hpp"
#include "rubdyn/study/case_runner.hpp"
#include "rubdyn/study/run.hpp"
#include "rubdyn/study/stability_map.hpp"
#include "rubdyn/study/study_parameters.hpp"
#include "rubdyn/study/sweep.hpp"

namespace rubdyn {
namespace {

const std::string kExamples = RUBDYN_EXAMPLES_DIR;

Study plowing_study() { return read_study_file(kExamples + "/paper/fig11_plowing_base.toml"); }

// Two runs of the same study on the same machine are bitwise identical: the integrator has no
// randomness and no threading inside one run, so "the same" is checked exactly.
void expect_same_run(const TransientResult& a, const TransientResult& b) {
  ASSERT_EQ(a.status, b.status);
  ASSERT_EQ(a.time.size(), b.time.size());
  EXPECT_EQ(a.final_state.q, b.final_state.q);
  ASSERT_EQ(a.probe_displacement.size(), b.probe_displacement.size());
  for (std::size_t p = 0; p < a.probe_displacement.size(); ++p)
    EXPECT_EQ(a.probe_displacement[p], b.probe_displacement[p]);
}

TEST(StudyValues, ReadAndWriteByTheKeyPathsOfTheStudyFile) {
  Study s = plowing_study();
  const auto& fan = std::get<BladedDiskParameters>(s.interactions.at(0).parameters);
  EXPECT_EQ(study_value(s, "interaction.plowing.coefficient"), fan.plow.coefficient);
  EXPECT_EQ(study_value(s, "interaction[1].blades"), 16.0);
  EXPECT_NEAR(study_value(s, "speed.rpm"), 9000.0, 1e-9);
  // The file's other spelling of D, lbm/in³ (the model is in in-lbf-s): D = value / g_c.
  EXPECT_NEAR(study_value(s, "interaction.plowing.coefficient_lbm_per_in3"),
              fan.plow.coefficient * 386.08858267716535, 1e-15);

  set_study_value(s, "interaction.plowing.coefficient", 2e-5);
  set_study_value(s, "interaction.plowing.incidence_deg", 30.0);
  set_study_value(s, "speed.rpm", 6000.0);
  set_study_value(s, "damping.g", 0.01);
  const auto& changed = std::get<BladedDiskParameters>(s.interactions[0].parameters);
  EXPECT_EQ(changed.plow.coefficient, 2e-5);
  EXPECT_NEAR(changed.plow.incidence, 30.0 * std::acos(-1.0) / 180, 1e-15);
  EXPECT_NEAR(s.speed.speed(0.0), 6000.0 * 2 * std::acos(-1.0) / 60, 1e-9);
  ASSERT_TRUE(s.damping && std::holds_alternative<StructuralDamping>(*s.damping));
  EXPECT_EQ(std::get<StructuralDamping>(*s.damping).g, 0.01);
}

TEST(StudyValues, RefusedValuesLeaveTheStudyUnchangedAndNameThePath) {
  Study s = plowing_study();
  const double d = study_value(s, "interaction.plowing.coefficient");
  auto key_of = [&](std::string_view path, double v) {
    try {
      set_study_value(s, path, v);
    } catch (const InputError& e) {
      return e.key();
    }
    return std::string("no error");
  };
  EXPECT_EQ(key_of("interaction.blades", 0.0), "interaction.blades");  // the element refuses it
  EXPECT_EQ(key_of("interaction.blades", 2.5), "interaction.blades");  // not a whole number
  EXPECT_EQ(key_of("interaction.blades", 1e9), "interaction.blades");  // beyond 100000
  // The element's own rules are the reader's: the tips would start inside the casing, and a
  // plowing disk takes no friction (the tangential force is one or the other).
  EXPECT_EQ(key_of("interaction.casing_radius", 1.0), "interaction.casing_radius");
  EXPECT_EQ(key_of("interaction.friction", 0.1), "interaction.friction");
  EXPECT_EQ(key_of("damping.g", -0.1), "damping.g");                      // the model's rule
  EXPECT_EQ(key_of("transient.time_step", 10.0), "transient.time_step");  // above the duration
  EXPECT_EQ(key_of("interaction.plowing.coefficient", std::nan("")),
            "interaction.plowing.coefficient");
  EXPECT_EQ(key_of("interaction.no_such_key", 1.0), "interaction.no_such_key");
  EXPECT_EQ(key_of("interaction[2].stiffness", 1.0), "interaction[2].stiffness");
  EXPECT_EQ(key_of("model.disk[1].mass", 1.0), "model.disk[1].mass");
  EXPECT_EQ(key_of("damping.zeta", 0.1), "damping.zeta");  // the study's damping is structural
  EXPECT_EQ(key_of("speed.start", 0.1), "speed.start");    // a constant speed has no start
  EXPECT_EQ(key_of("a..b", 1.0), "a..b");
  EXPECT_EQ(study_value(s, "interaction[1].blades"), 16.0);
  EXPECT_EQ(study_value(s, "interaction.plowing.coefficient"), d);
}

TEST(StudyValues, SpinDownAndTableSpeedsByTheirOwnKeys) {
  Study s = read_study_file(kExamples + "/blade_out/spin_down_6000rpm.toml");
  ASSERT_EQ(s.speed.kind(), SpeedProfile::Kind::SpinDown);
  set_study_value(s, "speed.stop", 2.0);
  set_study_value(s, "speed.rpm", 3000.0);
  EXPECT_EQ(s.speed.kind(), SpeedProfile::Kind::SpinDown);
  EXPECT_NEAR(s.speed.speed(0.0), 3000.0 * 2 * std::acos(-1.0) / 60, 1e-9);
  EXPECT_EQ(s.speed.corners().back(), 2.0);
  EXPECT_EQ(s.speed.speed(2.0), 0.0);
  s.speed = SpeedProfile::table({0.0, 1.0}, {100.0, 50.0});
  set_study_value(s, "speed.rad_s[2]", 20.0);
  EXPECT_EQ(s.speed.speed(1.0), 20.0);
  EXPECT_EQ(study_value(s, "speed.time[2]"), 1.0);
}

TEST(StudyValues, AHeldSpoolsSpeedByItsOwnKey) {
  // The two-spool blade-out holds its HP spool at 9000 rpm: an uncertainty run may vary it.
  Study s = read_study_file(kExamples + "/two_spool/two_spool_blade_out.toml");
  EXPECT_NEAR(study_value(s, "speed.spool[1].rpm"), 9000.0, 1e-9);
  set_study_value(s, "speed.spool[1].rpm", 8000.0);
  EXPECT_NEAR(s.held_spools[0].speed, rpm_to_rad_s(8000.0), 1e-12);
  EXPECT_NEAR(study_value(s, "speed.spool[1].rad_s"), rpm_to_rad_s(8000.0), 1e-12);
  EXPECT_THROW(study_value(s, "speed.spool[2].rpm"), InputError);
  EXPECT_THROW(set_study_value(s, "speed.spool[1].rpm", -1.0), InputError);
}

TEST(SpeedProfiles, TheFirstTimeAtASpeed) {
  // Up from rest to 300 rad/s in 1 s, down to 100 at 2 s: each speed is met first on the way up.
  const SpeedProfile p = SpeedProfile::table({0.0, 1.0, 2.0}, {0.0, 300.0, 100.0});
  EXPECT_DOUBLE_EQ(*p.first_time_at(150.0), 0.5);
  EXPECT_DOUBLE_EQ(*p.first_time_at(300.0), 1.0);
  EXPECT_DOUBLE_EQ(*p.first_time_at(0.0), 0.0);
  EXPECT_FALSE(p.first_time_at(301.0).has_value());
  const SpeedProfile down = SpeedProfile::spin_down(400.0, 0.5, 1.5);
  EXPECT_DOUBLE_EQ(*down.first_time_at(400.0), 0.0);
  EXPECT_DOUBLE_EQ(*down.first_time_at(100.0), 1.25);
  EXPECT_DOUBLE_EQ(*down.first_time_at(0.0), 1.5);
  EXPECT_FALSE(SpeedProfile::constant(10.0).first_time_at(5.0).has_value());
}

TEST(StudyValues, AFreeSpeedsDragAndABladeReleaseByTheirOwnKeys) {
  // The inputs an uncertainty study varies: the drag, and the blade's mass and where it is.
  Study s = read_study_file(kExamples + "/blade_out/free_spin_release_6000rpm.toml");
  EXPECT_EQ(study_value(s, "speed.torque.drag[1]"), 200.0);
  set_study_value(s, "speed.torque.drag[3]", 0.02);
  EXPECT_EQ(s.free_spin->drag_quadratic, 0.02);
  set_study_value(s, "speed.rpm", 5000.0);  // Ω(0) of the free speed
  EXPECT_NEAR(s.speed.speed(0.0), 5000.0 * 2 * std::acos(-1.0) / 60, 1e-9);
  set_study_value(s, "blade_release.mass", 0.02);  // the one release: its index may be left out
  set_study_value(s, "blade_release[1].angle_deg", 90.0);
  EXPECT_EQ(s.blade_releases[0].mass, 0.02);
  EXPECT_NEAR(s.blade_releases[0].angle, std::acos(-1.0) / 2, 1e-15);
  EXPECT_NEAR(study_value(s, "blade_release[1].angle_deg"), 90.0, 1e-12);
  // Refused, naming the path: a negative drag, a blade heavier than its disk (0.4).
  for (const auto& [path, value] :
       {std::pair{"speed.torque.drag[2]", -1.0}, std::pair{"blade_release[1].mass", 0.5}}) {
    try {
      set_study_value(s, path, value);
      ADD_FAILURE() << path << " = " << value << " was accepted";
    } catch (const InputError& e) {
      EXPECT_EQ(e.key(), path);
    }
  }
  EXPECT_EQ(s.blade_releases[0].mass, 0.02);
  // A prescribed speed has no torques.
  Study prescribed = read_study_file(kExamples + "/blade_out/spin_down_6000rpm.toml");
  EXPECT_THROW(study_value(prescribed, "speed.torque.drag[1]"), InputError);
}

TEST(StudyValues, MeanWhatTheSameKeyPathsMeanInTheSweepFile) {
  // Every case of the committed sweep, made by setting the study's numbers in code, runs exactly
  // as the case made by the sweep file (the base file with the values written in, re-read).
  const SweepDefinition sweep =
      read_sweep_file(kExamples + "/sweeps/radial_gap_stiffness_speed.toml");
  const std::vector<Study> from_file = sweep_case_studies(sweep, read_sweep_inputs(sweep));
  const CaseStudy in_code = vary_study(read_study_file(sweep.study_path), parameter_paths(sweep));
  for (const std::size_t c : {std::size_t{0}, std::size_t{7}, sweep.cases.size() - 1}) {
    Study a = from_file[c], b = in_code(sweep.cases[c]);
    a.transient.duration = b.transient.duration = 0.05;  // enough to rub; keeps the test short
    expect_same_run(run(a), run(b));
  }
}

TEST(StudySweep, ThreadsDoNotChangeTheRecords) {
  SweepDefinition sweep;
  sweep.title = "disk plowing coefficient";
  sweep.parameters = {{"interaction.plowing.coefficient", {}, {}, {}}};
  sweep.cases = grid_cases({{1e-6, 1e-5, 3e-5, 1e-4}});
  Study base = plowing_study();
  base.transient.duration = 0.05;
  const CaseStudy cases = vary_study(base, parameter_paths(sweep));
  SweepControl one, two;
  two.threads = 2;
  std::atomic<int> recorded{0};
  two.recorded = [&](const SweepRecord&) { ++recorded; };
  const std::vector<SweepRecord> a = run_sweep(sweep, cases, one), b = run_sweep(sweep, cases, two);
  ASSERT_EQ(a.size(), 4u);
  ASSERT_EQ(b.size(), 4u);
  EXPECT_EQ(recorded.load(), 4);
  const int peak = metric_index("max_radial_displacement");
  for (std::size_t c = 0; c < a.size(); ++c) {
    EXPECT_EQ(a[c].id, c);
    EXPECT_EQ(b[c].id, c);
    EXPECT_EQ(a[c].status, "completed");
    EXPECT_EQ(a[c].metrics[peak], b[c].metrics[peak]);
    EXPECT_EQ(a[c].values, sweep.cases[c]);
  }
  EXPECT_GT(a[3].metrics[peak], 0.0);
}

TEST(StudySweep, ADefinitionWithoutParametersOrWithShortRowsIsRefused) {
  SweepDefinition sweep;
  const CaseStudy same = [](const std::vector<double>&) { return Study{}; };
  EXPECT_THROW(case_studies(sweep, same), InputError);  // no parameter
  sweep.parameters = {{"speed.rpm", {}, {}, {}}};
  sweep.cases = {{1000.0}, {}};
  EXPECT_THROW(case_studies(sweep, same), InputError);  // case 1 has no value
  EXPECT_THROW(stability_map(sweep, same), InputError);
}

TEST(StudySweep, ABadValueNamesTheParameterBeforeAnyRun) {
  SweepDefinition sweep;
  sweep.parameters = {{"interaction.blades", {"sweep.toml", 4, 1}, {}, {}}};
  sweep.cases = {{8}, {0}};
  try {
    case_studies(sweep, vary_study(plowing_study(), parameter_paths(sweep)));
    FAIL() << "blades = 0 was accepted";
  } catch (const InputError& e) {
    EXPECT_EQ(e.where().file, "sweep.toml");
    EXPECT_EQ(e.where().line, 4);
    EXPECT_NE(std::string(e.what()).find("parameter \"interaction.blades\" (case 1, value 0)"),
              std::string::npos)
        << e.what();
  }
}

TEST(CaseRunner, RunsEveryCaseOnceStopsOnRequestAndRethrows) {
  std::vector<std::atomic<int>> runs(50);
  run_cases(runs.size(), 2, [&](std::size_t k, const std::function<bool()>&) {
    ++runs[k];
    return true;
  });
  for (const auto& r : runs) EXPECT_EQ(r.load(), 1);

  std::atomic<int> started{0};
  run_cases(
      100, 2,
      [&](std::size_t, const std::function<bool()>&) {
        ++started;
        return true;
      },
      [&] { return started.load() >= 3; });
  EXPECT_LE(started.load(), 4);  // each of the 2 workers may take one case as the stop comes

  EXPECT_THROW(run_cases(10, 2,
                         [](std::size_t k, const std::function<bool()>&) -> bool {
                           if (k == 3) throw std::runtime_error("case 3");
                           return true;
                         }),
               std::runtime_error);
}

TEST(StudyRun, AGivenInitialStateMovesItsDofs) {
  // A free vibration from a given displacement: no load or element reaches the axial DOF, so
  // only the moving-DOF rule of build() integrates it.
  Study s = read_study_file(kExamples + "/blade_out/constant_2000rpm.toml");
  s.loads = {};
  s.interactions.clear();
  s.transient.duration = 0.01;
  s.transient.initial = TransientSettings::Initial::Given;
  s.transient.q0 = Vector::Zero(s.model->dof_count());
  s.transient.v0 = Vector::Zero(s.model->dof_count());
  const Index uz = global_dof(s.model->node_index(1), Dof::Uz);
  s.transient.q0[uz] = 1e-3;
  s.transient.probe_nodes = {s.model->node_index(1)};
  const StudySystem built = build(s);
  EXPECT_GE(built.transient->local_index(uz), 0);
  const TransientResult r = run(s);
  ASSERT_EQ(r.status, TransientResult::Status::Completed) << r.message;
  EXPECT_NE(r.probe_displacement[0](r.time.size() - 1, 2), 0.0);  // it moved

  s.transient.probe_nodes = {99};  // a node id given where a position is expected
  EXPECT_THROW(run(s), ModelError);

  s.transient.q0.resize(3);  // a mis-sized state is refused with a reason, never read past
  EXPECT_THROW(build(s), ModelError);
}

TEST(StudyRun, AContactClosedAtTheStartIsAWarningWithItsPenetration) {
  // The 16-blade plowing study started 0.25 in off centre toward +x: 0.05 in beyond the 0.2 in
  // clearance, so the blade at β = 0 starts 0.05 in deep.
  Study s = plowing_study();
  s.transient.duration = 1e-3;
  s.transient.initial = TransientSettings::Initial::Given;
  s.transient.q0 = Vector::Zero(s.model->dof_count());
  s.transient.v0 = Vector::Zero(s.model->dof_count());
  s.transient.q0[global_dof(s.model->node_index(1), Dof::Ux)] = 0.25;
  const TransientResult r = run(s);
  ASSERT_EQ(r.warnings.size(), 1u);
  EXPECT_NE(r.warnings[0].find("\"fan\" (bladed_disk) is in contact at t = 0"), std::string::npos)
      << r.warnings[0];
  EXPECT_NE(r.warnings[0].find("penetration of 0.05 in"), std::string::npos) << r.warnings[0];
  Study centred = plowing_study();
  centred.transient.duration = 1e-3;
  EXPECT_TRUE(run(centred).warnings.empty());  // from rest, centred: no contact at t = 0
}

TEST(StudyRun, ACancelFlagStopsTheRunAndKeepsWhatWasComputed) {
  Study s = plowing_study();
  std::atomic<bool> cancel{false};
  RunControl control;
  control.cancel = &cancel;
  control.progress = [&](double t) {
    if (t >= 0.01) cancel = true;  // as another thread would
    return true;
  };
  const TransientResult r = run(s, control);
  EXPECT_EQ(r.status, TransientResult::Status::Interrupted);
  EXPECT_GE(r.final_state.time, 0.01);
  EXPECT_LT(r.final_state.time, 0.0101);  // stopped at the next step (h = 50 µs)
  EXPECT_EQ(r.time.back(), r.final_state.time);
}

TEST(StudyRun, InteractionsAreCheckedWhenBuilt) {
  Study s = plowing_study();
  s.interactions[0].node = 99;
  EXPECT_THROW(build(s), ModelError);
  s = plowing_study();
  s.interactions[0].case_node = s.interactions[0].node;  // a case node must be another node
  EXPECT_THROW(build(s), ModelError);
  s.interactions[0].case_node = 2;  // every type takes one: the bladed disk on node 2
  EXPECT_NO_THROW(build(s));
  s = plowing_study();
  s.interactions.push_back(s.interactions[0]);  // the same name twice
  EXPECT_THROW(build(s), ModelError);
  EXPECT_THROW(interaction_parameters<RadialGapParameters>(s, s.interactions[0].name), ModelError);
  EXPECT_THROW(interaction(s, "no such"), ModelError);
}

TEST(StudyRun, ASystemBuiltFromATemporaryLinearSystemStaysValid) {
  // The transient system shares what it is built from, so a temporary cannot dangle.
  const Study s = plowing_study();
  const StudySystem built = build(s);
  const RotorTransientSystem from_temporary(build_linear_system(*built.model), s.speed, s.loads,
                                            built.interactions);
  TransientSettings t = s.transient;
  t.duration = 0.02;
  expect_same_run(run_transient(*built.model, from_temporary, t),
                  run_transient(*built.model, *built.transient, t));
}

}  // namespace
}  // namespace rubdyn

namespace rubdyn {
namespace {

TEST(StudyAnalyses, OneCallEachGivesWhatTheAnalysisLayerGives) {
  const Study s = read_study_file(kExamples + "/blade_out/constant_2000rpm.toml");
  const RotorModel& model = *s.model;
  const ModalSolver solver(build_linear_system(model), ModalOptions{});
  const ModalResult direct = solver.solve(300.0), one_call = modes(model, 300.0);
  ASSERT_EQ(direct.modes.size(), one_call.modes.size());
  for (std::size_t i = 0; i < direct.modes.size(); ++i)
    EXPECT_EQ(direct.modes[i].eigenvalue, one_call.modes[i].eigenvalue);

  CampbellOptions c;
  c.speeds = {0.0, 200.0, 400.0};
  const CampbellResult a = campbell_diagram(solver, c), b = campbell(model, c);
  ASSERT_EQ(a.critical_speeds.size(), b.critical_speeds.size());
  for (std::size_t i = 0; i < a.critical_speeds.size(); ++i)
    EXPECT_EQ(a.critical_speeds[i].speed, b.critical_speeds[i].speed);

  const UnbalanceResponse u = unbalance(model, s.loads.unbalances, {100.0, 200.0});
  EXPECT_EQ(u.amplitudes.size(), 2u);

  LoadSet gravity;
  gravity.gravity = Eigen::Vector3d(0, -386.088, 0);
  const Vector q = static_deflection(model, gravity);
  EXPECT_LT(q[global_dof(model.node_index(1), Dof::Uy)], 0.0);  // it sags under gravity
  EXPECT_THROW(static_deflection(model, s.loads), ModelError);  // unbalances are not static
  EXPECT_THROW(static_deflection(model, LoadSet{}), ModelError);
}

}  // namespace
}  // namespace rubdyn

namespace rubdyn {
namespace {

TEST(StudyRun, MisSizedVectorsAreRefusedAtTheBoundary) {
  // Always on, also in release builds: a binding's wrong-sized array must never be read past.
  const StudySystem built = build(plowing_study());
  const Index n = built.transient->size();
  EXPECT_THROW(built.transient->expand(Vector::Zero(n + 1)), ModelError);
  EXPECT_THROW(built.transient->restrict(Vector::Zero(3)), ModelError);
  ForceContribution out;
  EXPECT_THROW(built.transient->evaluate_force(0, 0.0, Vector::Zero(3), Vector::Zero(n), out),
               ModelError);
  EXPECT_THROW(built.transient->evaluate_force(7, 0.0, Vector::Zero(n), Vector::Zero(n), out),
               ModelError);
  EXPECT_THROW(built.interactions[0]->evaluate({}, Vector::Zero(2), Vector::Zero(6), out),
               ModelError);
  GeneralizedAlphaIntegrator integrator(*built.transient,
                                        TimeScheme::newmark_average_acceleration(), StepControl{});
  EXPECT_THROW(integrator.initial_state(0.0, Vector::Zero(n - 1), Vector::Zero(n)), ModelError);
}

}  // namespace
}  // namespace rubdyn

namespace rubdyn {
namespace {

TEST(StudyStabilityMap, CurvesOnThreadsGiveTheSameMap) {
  // Two damping curves of the plowing rotor's steady rub along the plowing coefficient: each
  // curve is continued on its own, so two threads must reproduce one thread exactly.
  SweepDefinition sweep;
  sweep.parameters = {{"interaction.plowing.coefficient", {}, {}, {}}, {"damping.g", {}, {}, {}}};
  sweep.cases = grid_cases({{1e-6, 1e-5, 1e-4}, {0.01, 0.03}});
  const CaseStudy cases = vary_study(plowing_study(), parameter_paths(sweep));
  std::atomic<std::size_t> reported{0};
  const StabilityMap one = stability_map(sweep, cases, {}, 1);
  const StabilityMap two = stability_map(
      sweep, cases, [&](std::size_t, std::size_t) { ++reported; }, 2);
  EXPECT_EQ(reported.load(), sweep.cases.size());
  ASSERT_EQ(one.curves.size(), 2u);
  ASSERT_EQ(two.points.size(), one.points.size());
  for (std::size_t i = 0; i < one.points.size(); ++i) {
    ASSERT_EQ(one.points[i].solved, two.points[i].solved) << one.points[i].message;
    if (one.points[i].solved) {
      EXPECT_EQ(one.points[i].result.growth_rate, two.points[i].result.growth_rate);
    }
  }
  for (std::size_t k = 0; k < one.curves.size(); ++k) {
    EXPECT_EQ(one.curves[k].onset.has_value(), two.curves[k].onset.has_value());
    if (one.curves[k].onset) {
      EXPECT_EQ(*one.curves[k].onset, *two.curves[k].onset);
    }
  }
}

}  // namespace
}  // namespace rubdyn

namespace rubdyn {
namespace {

// The monitors ask for the force at the state the integrator converged on, which it has just
// evaluated: that evaluation is kept, inputs with output, and given back only for exactly the
// same inputs. Checked against the element evaluated directly, bit for bit, also after another
// state and another system (with their own elements) were evaluated in between.
TEST(StudyRun, AMonitorsForceIsTheElementsOwnAtItsExactState) {
  const StudySystem first = build(plowing_study()), second = build(plowing_study());
  const RotorTransientSystem& sys = *first.transient;
  const Index n = sys.size();
  const std::vector<Index>& dofs = sys.forces()[0]->dofs();
  const auto state_with = [&](double ux) {  // the fan pushed into the casing by ux (in)
    Vector q = Vector::Zero(n), v = Vector::Constant(n, 0.3);
    q[sys.local_index(dofs[0])] = ux;  // the interaction's first DOF is its node's ux
    return std::pair{q, v};
  };
  const auto direct = [&](const StudySystem& s, double t, const Vector& q, const Vector& v) {
    Vector ql(static_cast<Index>(dofs.size())), vl(ql.size());
    for (std::size_t i = 0; i < dofs.size(); ++i) {
      ql[static_cast<Index>(i)] = q[s.transient->local_index(dofs[i])];
      vl[static_cast<Index>(i)] = v[s.transient->local_index(dofs[i])];
    }
    ForceContribution c;
    s.transient->forces()[0]->evaluate(s.transient->kinematics(t), ql, vl, c);
    return c;
  };
  const auto [qa, va] = state_with(0.5);
  const auto [qb, vb] = state_with(0.7);
  const double t = 0.01;
  Vector g = Vector::Zero(n);
  NonlinearTangent tangent;
  sys.add_nonlinear_force(t, qa, va, g, &tangent);
  const ForceContribution expected_a = direct(first, t, qa, va);
  ASSERT_TRUE(expected_a.active);
  ASSERT_GT(expected_a.dissipated_power, 0.0);
  ForceContribution out;
  sys.evaluate_force(0, t, qa, va, out);  // the state just evaluated
  EXPECT_EQ(out.force, expected_a.force);
  EXPECT_EQ(out.dissipated_power, expected_a.dissipated_power);
  EXPECT_EQ(out.contacts, expected_a.contacts);

  sys.evaluate_force(0, t, qb, vb, out);  // another state: evaluated afresh
  const ForceContribution expected_b = direct(first, t, qb, vb);
  EXPECT_EQ(out.force, expected_b.force);
  EXPECT_NE(out.force, expected_a.force);
  sys.evaluate_force(0, 2 * t, qa, va, out);  // the same q at another time: afresh too
  EXPECT_EQ(out.force, direct(first, 2 * t, qa, va).force);

  g.setZero();
  second.transient->add_nonlinear_force(t, qb, vb, g, nullptr);  // another system's element
  sys.evaluate_force(0, t, qa, va, out);
  EXPECT_EQ(out.force, expected_a.force);
  EXPECT_EQ(out.dissipated_power, expected_a.dissipated_power);
}

}  // namespace
}  // namespace rubdyn
