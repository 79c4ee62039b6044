// Energy balance over a rub run (issue: work of the unbalance = Δ kinetic + Δ potential energy
// + damping losses + rub work). A disk on springs at constant speed rubs a radial gap; the
// energies are summed from the recorded states at every step. Rub work is never negative.
#include <gtest/gtest.h>

#include <cmath>

#include "rubdyn/elements/rigid_disk.hpp"
#include "rubdyn/elements/spring_damper.hpp"
#include "rubdyn/interaction/radial_gap.hpp"
#include "rubdyn/io/study_reader.hpp"
#include "rubdyn/study/run.hpp"
#include "support/test_models.hpp"

namespace rubdyn {
namespace {

struct Balance {
  double unbalance_work = 0, kinetic = 0, potential = 0, contact = 0, damping = 0, rub = 0;
  double residual() const {
    return unbalance_work - (kinetic + potential + contact + damping + rub);
  }
};

Balance run(double mu, double h) {
  const double m = 10.0, k = 1e6, c = 200.0, g = 1e-4, kc = 5e6, U = 1e-3, w = 250.0;
  const RotorModel model = test::disk_on_springs(m, 0.02, 0.01, k, c, k);
  const LinearRotorSystem linear = build_linear_system(model);
  RadialGapParameters p;
  p.clearance = g;
  p.stiffness = kc;
  p.friction = PiecewiseLinear(mu);
  LoadSet loads;
  loads.unbalances.push_back({0, U, 0.0, 0.0});
  const RotorTransientSystem system(linear, SpeedProfile::constant(w), loads,
                                    {std::make_shared<RadialGap>("gap", 0, std::nullopt, p)});
  TransientSettings settings;
  settings.duration = 0.2;
  settings.control.time_step = h;
  settings.probe_nodes = {0};
  const TransientResult r = run_transient(model, system, settings);
  EXPECT_EQ(r.status, TransientResult::Status::Completed);
  const Matrix& q = r.probe_displacement[0];
  const Matrix& v = r.probe_velocity[0];
  Balance b;
  const auto n = static_cast<Index>(r.time.size());
  auto power = [&](Index i) {  // unbalance power and damping power at sample i
    const double t = r.time[static_cast<std::size_t>(i)];
    const double fx = U * w * w * std::cos(w * t), fy = U * w * w * std::sin(w * t);
    return std::pair{fx * v(i, 0) + fy * v(i, 1), c * (v(i, 0) * v(i, 0) + v(i, 1) * v(i, 1))};
  };
  for (Index i = 1; i < n; ++i) {
    const double dt = r.time[static_cast<std::size_t>(i)] - r.time[static_cast<std::size_t>(i - 1)];
    const auto [pu1, pd1] = power(i);
    const auto [pu0, pd0] = power(i - 1);
    b.unbalance_work += 0.5 * (pu1 + pu0) * dt;
    b.damping += 0.5 * (pd1 + pd0) * dt;
  }
  const Index e = n - 1;
  b.kinetic = 0.5 * m * (v(e, 0) * v(e, 0) + v(e, 1) * v(e, 1));
  b.potential = 0.5 * k * (q(e, 0) * q(e, 0) + q(e, 1) * q(e, 1));
  const double delta = std::max(0.0, std::hypot(q(e, 0), q(e, 1)) - g);
  b.contact = 0.5 * kc * delta * delta;
  b.rub = r.interactions[0].work.back();
  for (double wk : r.interactions[0].work) EXPECT_GE(wk, -1e-12 * b.unbalance_work);
  EXPECT_GT(*std::max_element(r.interactions[0].contacts.begin(), r.interactions[0].contacts.end()),
            0);
  return b;
}

TEST(RubEnergyBalance, WorkOfTheUnbalanceIsAccountedFor) {
  // Average acceleration conserves the discrete energy of the linear part exactly; the contact
  // force's discrete work differs from its potential, and the trapezoidal power sums from the
  // exact work, by O((ω_c h)²) with ω_c = √((k + k_c)/m) ≈ 775 rad/s the in-contact frequency:
  // (ω_c h)²/12 = 5e-6 at h = 1e-5 s. The residual must stay below 1e-5 of the unbalance work at
  // h = 1e-5 and 5e-6 s (measured: 3e-7 and 5e-8 without friction, 3e-8 and 2e-8 with it).
  for (double mu : {0.0, 0.1}) {
    const Balance coarse = run(mu, 1e-5), fine = run(mu, 5e-6);
    SCOPED_TRACE(::testing::Message() << "mu = " << mu);
    EXPECT_GT(coarse.unbalance_work, 0.0);
    EXPECT_LT(std::abs(fine.residual()), 1e-5 * fine.unbalance_work);
    EXPECT_LT(std::abs(coarse.residual()), 1e-5 * coarse.unbalance_work)
        << "unbalance " << coarse.unbalance_work << " kinetic " << coarse.kinetic << " potential "
        << coarse.potential << " contact " << coarse.contact << " damping " << coarse.damping
        << " rub " << coarse.rub;
    if (mu == 0.0)
      EXPECT_EQ(coarse.rub, 0.0);
    else
      EXPECT_GT(coarse.rub, 0.0);
  }
}

TEST(RubIntegrator, DenseAndSparsePathsAgreeWithContact) {
  // The same rubbing run on the dense path (explicit inverse) and on the sparse path (sparse LU
  // with the contact tangent in a fixed pattern) must agree to round-off amplified by the
  // contact's Newton iterations: 1e-9 of the peak displacement.
  const double m = 10.0, k = 1e6, c = 200.0;
  const RotorModel model = test::disk_on_springs(m, 0.02, 0.01, k, c, k);
  const LinearRotorSystem linear = build_linear_system(model);
  RadialGapParameters p;
  p.clearance = 1e-4;
  p.stiffness = 5e6;
  p.friction = PiecewiseLinear(0.05);
  LoadSet loads;
  loads.unbalances.push_back({0, 1e-3, 0.0, 0.0});
  const RotorTransientSystem system(linear, SpeedProfile::constant(250.0), loads,
                                    {std::make_shared<RadialGap>("gap", 0, std::nullopt, p)});
  auto run = [&](Index dense_limit) {
    TransientSettings settings;
    settings.duration = 0.1;
    settings.control.time_step = 1e-5;
    settings.control.dense_limit = dense_limit;
    settings.probe_nodes = {0};
    return run_transient(model, system, settings);
  };
  const TransientResult dense = run(1000), sparse = run(0);
  ASSERT_EQ(dense.status, TransientResult::Status::Completed);
  ASSERT_EQ(sparse.status, TransientResult::Status::Completed);
  const double peak = dense.probe_displacement[0].leftCols(2).cwiseAbs().maxCoeff();
  EXPECT_GT(peak, 1e-4);  // it rubs
  EXPECT_LT((dense.probe_displacement[0] - sparse.probe_displacement[0]).cwiseAbs().maxCoeff(),
            1e-9 * peak);
  const auto& contacts = sparse.interactions[0].contacts;
  EXPECT_GT(*std::max_element(contacts.begin(), contacts.end()), 0);
}

TEST(RubIntegrator, LowRankUpdateAgreesWithSparseLuOnTheReferenceRotor) {
  // The low-rank update factorises only the contact's p×p block per Newton iteration (Woodbury)
  // when the tangent touches few DOFs: 16 plowing blades on the disk node (6 of 36 active DOFs),
  // on the dense path (explicit inverse) and on the sparse one (sparse LU and J⁻¹ E_P). Sparse
  // LU of the whole iteration matrix at every iteration is an independent solve; all three must
  // agree to round-off amplified over the run: 1e-8 of the peak.
  const Study study =
      read_study_file(std::string(RUBDYN_EXAMPLES_DIR) + "/paper/fig11_plowing_base.toml");
  const StudySystem system = build(study);
  auto run_with = [&](Index dense_limit, bool low_rank) {
    TransientSettings settings = study.transient;
    settings.duration = 0.03;
    settings.control.dense_limit = dense_limit;
    settings.control.low_rank_updates = low_rank;
    return run(system, settings);
  };
  const TransientResult dense = run_with(1000, true), sparse = run_with(0, false),
                        sparse_low_rank = run_with(0, true);
  ASSERT_EQ(dense.status, TransientResult::Status::Completed);
  ASSERT_EQ(sparse.status, TransientResult::Status::Completed);
  ASSERT_EQ(sparse_low_rank.status, TransientResult::Status::Completed);
  EXPECT_GT(dense.stats.low_rank_updates, 100);  // the low-rank path ran
  EXPECT_GT(sparse_low_rank.stats.low_rank_updates, 100);
  EXPECT_EQ(sparse.stats.low_rank_updates, 0);
  // The update replaces the factorisations of the rubbing iterations.
  EXPECT_LT(sparse_low_rank.stats.factorizations * 10, sparse.stats.factorizations);
  const auto& contacts = dense.interactions[0].contacts;
  EXPECT_GT(*std::max_element(contacts.begin(), contacts.end()), 0);  // the blades rub
  const double peak = dense.probe_displacement[0].leftCols(2).cwiseAbs().maxCoeff();
  EXPECT_LT((dense.probe_displacement[0] - sparse.probe_displacement[0]).cwiseAbs().maxCoeff(),
            1e-8 * peak);
  EXPECT_LT(
      (sparse_low_rank.probe_displacement[0] - sparse.probe_displacement[0]).cwiseAbs().maxCoeff(),
      1e-8 * peak);
}

}  // namespace
}  // namespace rubdyn
