// Scalar metrics of a run, on a hand-built TransientResult whose peaks are known by construction.
#include <gtest/gtest.h>

#include "rubdyn/analysis/transient_metrics.hpp"
#include "support/test_models.hpp"

namespace rubdyn {
namespace {

TEST(TransientMetrics, PeaksWorkAndContactShareOfAHandBuiltRun) {
  const RotorModel model = test::disk_on_springs(1.0, 0.1, 0.05, 1e6, 0.0, 1e5);
  TransientResult r;
  r.status = TransientResult::Status::Diverged;
  r.time = {0.0, 0.1, 0.2, 0.4};  // uneven spacing: the share is a time average
  r.probe_nodes = {0};
  Matrix d = Matrix::Zero(4, 6);
  d(1, 0) = 3.0;
  d(1, 1) = 4.0;  // radial 5 at t = 0.1
  d(3, 0) = -6.0;
  d(3, 1) = 8.0;  // radial 10 at t = 0.4
  r.probe_displacement = {d};
  InteractionHistory ring;
  ring.contact_points = 4;
  ring.load = Matrix::Zero(4, 6);
  ring.load(2, 0) = 30.0;
  ring.load(2, 1) = -40.0;  // in-plane 50 at row 2
  ring.contacts = {0, 2, 4, 0};
  ring.max_penetration = {0.0, 1e-3, 2e-3, 0.0};
  ring.work = {0.0, 1.0, 2.5, 3.0};
  InteractionHistory gap;
  gap.contact_points = 1;
  gap.load = Matrix::Zero(4, 6);
  gap.load(3, 1) = 20.0;
  gap.contacts = {0, 0, 1, 1};
  gap.max_penetration = {0.0, 0.0, 5e-3, 4e-3};
  gap.work = {0.0, 0.0, 0.5, 1.5};
  r.interactions = {ring, gap};
  // Two supports: the second's radial force 13 at t = 0.2 is the peak; the first's axial force
  // 7 and bending moment 10 are the largest of those.
  SupportLoadHistory front{"front", 0, Matrix::Zero(4, 6)};
  front.load(1, 0) = 12.0;  // radial 12 at t = 0.1
  front.load(3, 2) = -7.0;  // axial 7 at t = 0.4
  front.load(2, 3) = 6.0;
  front.load(2, 4) = 8.0;  // bending moment 10 at t = 0.2
  SupportLoadHistory rear{"rear", 0, Matrix::Zero(4, 6)};
  rear.load(2, 0) = 5.0;
  rear.load(2, 1) = 12.0;  // radial 13 at t = 0.2
  rear.load(0, 5) = 99.0;  // a torque: no part of these metrics
  r.supports = {front, rear};
  r.stats.steps = 40;
  r.stats.newton_iterations = 95;
  r.wall_time = 0.25;
  r.final_state.time = 0.4;

  const TransientMetrics m = transient_metrics(model, r);
  EXPECT_DOUBLE_EQ(m.max_radial_displacement, 10.0);
  EXPECT_EQ(m.max_radial_node, model.nodes()[0].id);
  EXPECT_DOUBLE_EQ(m.time_of_max_radial, 0.4);
  EXPECT_DOUBLE_EQ(m.max_contact_force, 50.0);
  EXPECT_DOUBLE_EQ(m.max_penetration, 5e-3);
  EXPECT_DOUBLE_EQ(m.rub_work, 4.5);  // 3.0 + 1.5: the last values, summed
  // Shares Σ contacts / Σ points (5 points): 0, 0.4, 1, 0.2. Trapezoid over 0.4 s:
  // (0.1·0.2 + 0.1·0.7 + 0.2·0.6) / 0.4 = 0.525.
  EXPECT_NEAR(m.contact_share, 0.525, 1e-14);  // round-off of the sums only
  EXPECT_EQ(m.status, TransientResult::Status::Diverged);
  EXPECT_EQ(m.steps, 40);
  EXPECT_EQ(m.newton_iterations, 95);
  EXPECT_DOUBLE_EQ(m.final_time, 0.4);
  EXPECT_DOUBLE_EQ(m.wall_time, 0.25);
  EXPECT_DOUBLE_EQ(m.max_support_force, 13.0);
  EXPECT_EQ(m.max_support_force_node, model.nodes()[0].id);
  EXPECT_DOUBLE_EQ(m.time_of_max_support_force, 0.2);
  EXPECT_DOUBLE_EQ(m.max_support_axial_force, 7.0);
  EXPECT_DOUBLE_EQ(m.max_support_moment, 10.0);

  const InteractionPeaks p = interaction_peaks(ring);
  EXPECT_EQ(p.max_contacts, 4);
  EXPECT_DOUBLE_EQ(p.share_of_rows_in_contact, 0.5);
}

TEST(TransientMetrics, ARunWithoutProbesOrInteractionsHasZeroPeaks) {
  const RotorModel model = test::disk_on_springs(1.0, 0.1, 0.05, 1e6, 0.0, 1e5);
  TransientResult r;
  r.time = {0.0, 0.1};
  const TransientMetrics m = transient_metrics(model, r);
  EXPECT_EQ(m.max_radial_displacement, 0.0);
  EXPECT_EQ(m.max_radial_node, 0);
  EXPECT_EQ(m.max_contact_force, 0.0);
  EXPECT_EQ(m.contact_share, 0.0);
  EXPECT_EQ(m.max_support_force, 0.0);
  EXPECT_EQ(m.max_support_force_node, 0);
}

}  // namespace
}  // namespace rubdyn
