// The Craig–Bampton reduction of a transient (theory.md §5.9) against the full model it
// reduces: a rub with friction and an unbalance at 6000 rpm on the reference rotor refined to 60
// elements (366 DOFs), whose probe history, peak and clamp load converge to the full model's as
// modes are added; and the runs it refuses.
#include <gtest/gtest.h>

#include <cmath>

#include "rubdyn/analysis/reduced_system.hpp"
#include "rubdyn/core/error.hpp"
#include "rubdyn/io/study_reader.hpp"
#include "rubdyn/study/run.hpp"
#include "rubdyn/validation/reference_models.hpp"

namespace rubdyn {
namespace {

// Figs. 7-8's radial gap (0.2 in, 5e5 lbf/in, mu = 0.1) at 6000 rpm, 0.05 s, the rotor refined.
Study refined_rub_study() {
  Study study =
      read_study_file(std::string(RUBDYN_EXAMPLES_DIR) + "/paper/fig7_radial_gap_6000rpm.toml");
  study.model = std::make_shared<const RotorModel>(validation::refined_reference_rotor(60));
  study.damping.reset();
  study.transient.duration = 0.05;
  return study;
}

TransientResult run_with(const Study& base, int modes) {
  Study study = base;
  study.transient.reduced_modes = modes;
  TransientResult r = run(study);
  EXPECT_EQ(r.status, TransientResult::Status::Completed) << r.message;
  return r;
}

double peak_of(const TransientResult& r) {
  return r.probe_displacement[0].leftCols(2).rowwise().norm().maxCoeff();
}

TEST(ModalReduction, ARubConvergesToTheFullModelAsModesAreAdded) {
  const Study study = refined_rub_study();
  const TransientResult full = run_with(study, 0);
  const double peak = peak_of(full);
  ASSERT_GT(peak, 0.2);  // past the clearance: it rubs
  const auto contacts = full.interactions[0].contacts;
  ASSERT_GT(*std::max_element(contacts.begin(), contacts.end()), 0);
  double last = 1e300;
  for (int modes : {2, 4, 8, 16}) {
    const TransientResult reduced = run_with(study, modes);
    ASSERT_EQ(reduced.time.size(), full.time.size());
    const double history =
        (reduced.probe_displacement[0] - full.probe_displacement[0]).cwiseAbs().maxCoeff() / peak;
    const double clamp = (reduced.supports[0].load - full.supports[0].load).cwiseAbs().maxCoeff() /
                         full.supports[0].load.cwiseAbs().maxCoeff();
    // The error falls as modes are added: measured 6.5e-2, 1.0e-2, 5.4e-4, 3.6e-5 of the peak
    // for 2, 4, 8, 16 modes (the clamp's load 7.4e-2 … 5.0e-5).
    EXPECT_LT(history, 0.5 * last) << modes << " modes";
    last = history;
    // The measure, the peak within 1 %, from 4 modes on; with 16 the whole history and
    // the clamp's load within 1e-4 (a 60-element shaft's higher modes hold little of the
    // response to an unbalance and a contact at the fan node, and to the clamp, all physical).
    if (modes >= 4) {
      EXPECT_NEAR(peak_of(reduced), peak, 0.01 * peak) << modes << " modes";
    }
    if (modes == 16) {
      EXPECT_LT(history, 1e-4);
      EXPECT_LT(clamp, 1e-4);
    }
  }
}

TEST(ModalReduction, AConstantLoadIsCarriedByItsStaticCorrection) {
  // Gravity on every node, no unbalance, no contact: the rotor sags and oscillates about the sag.
  // The interior's static response to the constant load is one more vector of the basis, so the
  // fan's mean sag is right even with a single mode: measured 1.0e-3 of the full model's off
  // (without the correction 0.105), within 3e-3 asked.
  Study study = refined_rub_study();
  study.loads.unbalances.clear();
  study.interactions.clear();
  study.loads.gravity = Eigen::Vector3d(0.0, -386.09, 0.0);  // in/s²
  study.transient.probe_nodes = {0};
  const TransientResult full = run_with(study, 0), reduced = run_with(study, 1);
  const double full_mean = full.probe_displacement[0].col(1).mean(),
               reduced_mean = reduced.probe_displacement[0].col(1).mean();
  ASSERT_LT(full_mean, 0.0);  // it sags
  EXPECT_NEAR(reduced_mean, full_mean, 3e-3 * std::abs(full_mean));
}

TEST(ModalReduction, KeepsTheContactAndLoadedDofsPhysical) {
  const Study study = refined_rub_study();
  const StudySystem system = build(study);
  const ReducedTransientSystem reduced(*system.transient, 8);
  // The gap's ux, uy at the fan node are the unbalance's too: two boundary DOFs; r = 8 modes,
  // no constant load (no gravity), 2 physical coordinates.
  EXPECT_EQ(reduced.boundary().size(), 2u);
  EXPECT_EQ(reduced.size(), 10);
  // A state given in z: its boundary coordinates are the physical displacements.
  Vector z = Vector::Zero(reduced.size());
  z[8] = 0.3;
  z[9] = -0.1;
  const Vector q = reduced.expand(z);
  EXPECT_EQ(q[reduced.boundary()[0]], 0.3);
  EXPECT_EQ(q[reduced.boundary()[1]], -0.1);
}

TEST(ModalReduction, RefusesWhatItCannotReduce) {
  Study study = refined_rub_study();
  study.transient.reduced_modes = 1000;  // more than the interior holds
  try {
    run(study);
    FAIL() << "expected a ModelError";
  } catch (const ModelError& e) {
    EXPECT_NE(std::string(e.what()).find("give 1 to"), std::string::npos) << e.what();
  }
  study.transient.reduced_modes = 8;
  study.transient.initial = TransientSettings::Initial::Static;
  EXPECT_THROW(run(study), ModelError);
  const Study free =
      read_study_file(std::string(RUBDYN_EXAMPLES_DIR) + "/blade_out/free_spin_6000rpm.toml");
  Study free_reduced = free;
  free_reduced.transient.reduced_modes = 8;
  try {
    run(free_reduced);
    FAIL() << "expected a ModelError";
  } catch (const ModelError& e) {
    EXPECT_NE(std::string(e.what()).find("prescribed speed"), std::string::npos) << e.what();
  }
}

}  // namespace
}  // namespace rubdyn
