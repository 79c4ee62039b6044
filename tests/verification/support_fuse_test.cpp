// A support fuse (load-reduction device, elements/spring_damper.hpp): a Jeffcott rotor, a disk of
// m = 10 kg with its tilts and axial and torsional DOFs held, on a bearing of k = 1e6 N/m and
// c = 2000 N·s/m that fails at a radial load of 40 N and keeps 1/4 of itself, over 10 ms. At
// Ω = 200 rad/s an unbalance U = 1e-3 kg·m drives it: intact, its steady load would be
// |k + iΩc| U Ω² / |k − mΩ² + iΩc| = 59.8 N, so it fails during the start. Checked:
// - the failure comes at the first step whose recorded load reaches 40 N, the one before below;
// - after the drop the bearing carries 1/4 of K q + C q̇;
// - the whirl settles on the modified rotor's unbalance response, U Ω² / |k_r − mΩ² + iΩc_r|
//   with k_r = k/4, c_r = c/4 (above its resonance now: 2.2e-4 m against 5.5e-5 m intact), the
//   same as rubdyn's unbalance response of the model with the residual bearing.
#include <gtest/gtest.h>

#include <cmath>
#include <complex>
#include <memory>
#include <numbers>

#include "rubdyn/io/model_reader.hpp"
#include "rubdyn/study/analyses.hpp"
#include "rubdyn/study/run.hpp"
#include "support/test_models.hpp"

namespace rubdyn {
namespace {

using test::jeffcott_model;

TEST(SupportFuse, FailsAtItsLoadAndTheWhirlBecomesTheWeakenedRotorsResponse) {
  const RotorModel model = read_model_string(
      jeffcott_model("kxx = 1e6\nkyy = 1e6\ncxx = 2000.0\ncyy = 2000.0\nfuse_load = 40.0\n"
                     "fuse_residual = 0.25\nfuse_time = 0.01\n"),
      "fused.toml");
  const double m = 10.0, speed = 200.0, U = 1e-3, k = 0.25e6, c = 500.0;
  const Study study = test::unbalanced_at_constant_speed(model, speed, U, 1.2, 800);
  const TransientResult r = run(build(study), study.transient);
  ASSERT_EQ(r.status, TransientResult::Status::Completed) << r.message;

  // One event: the fuse, at the first recorded step whose radial load reaches 40 N.
  ASSERT_EQ(r.events.size(), 1u);
  EXPECT_NE(r.events[0].description.find("support \"bearing\" fuse failed"), std::string::npos)
      << r.events[0].description;
  const Matrix& load = r.supports.at(0).load;
  const auto radial = [&](Index i) { return std::hypot(load(i, 0), load(i, 1)); };
  Index failed = -1;
  for (Index i = 0; i < static_cast<Index>(r.time.size()); ++i)
    if (r.time[static_cast<std::size_t>(i)] == r.events[0].time) failed = i;
  ASSERT_GT(failed, 0);
  EXPECT_GE(radial(failed), 40.0);      // the load that broke it
  EXPECT_LT(radial(failed - 1), 40.0);  // and the step before, intact and below
  EXPECT_GT(r.events[0].time, 0.0);

  // After the 10 ms drop the bearing carries 1/4 of K q + C q̇.
  const Matrix& q = r.probe_displacement[0];
  const Matrix& v = r.probe_velocity[0];
  const Index last = q.rows() - 1;
  EXPECT_NEAR(load(last, 0), 0.25 * (1e6 * q(last, 0) + 2000.0 * v(last, 0)), 1e-9 * 60.0);

  // Settled (decay time 2m/c_r = 0.04 s; over 25 of them after the failure): the weakened
  // rotor's response. Newmark at 800 steps a turn shifts the frequencies by (ωh)²/12 = 5e-6,
  // which the response 1.26 times above its resonance amplifies 4.4 times: 2.3e-5, and the
  // sampled peak adds 8e-6 (at 400 steps a turn it was 9e-5 in all). Tolerance 1e-4 (measured
  // 2.8e-5).
  double largest = 0;
  for (Index i = last - 800; i <= last; ++i) largest = std::max(largest, std::abs(q(i, 0)));
  const double expected =
      U * speed * speed / std::abs(std::complex<double>(k - m * speed * speed, speed * c));
  EXPECT_NEAR(largest / expected, 1.0, 1e-4);
  const RotorModel weakened = read_model_string(
      jeffcott_model("kxx = 0.25e6\nkyy = 0.25e6\ncxx = 500.0\ncyy = 500.0\n"), "weakened.toml");
  const UnbalanceResponse u = unbalance(weakened, {{weakened.node_index(1), U, 0.0, 0.0}}, {speed});
  EXPECT_NEAR(std::abs(u.amplitudes[0][global_dof(weakened.node_index(1), Dof::Ux)]) / expected,
              1.0, 1e-12);
}

TEST(SupportFuse, AFuseBelowItsLoadNeverFails) {
  const RotorModel model = read_model_string(
      jeffcott_model("kxx = 1e6\nkyy = 1e6\ncxx = 2000.0\ncyy = 2000.0\nfuse_load = 1000.0\n"),
      "fused.toml");
  const Study study = test::unbalanced_at_constant_speed(model, 200.0, 1e-3, 0.2, 400);
  const TransientResult r = run(build(study), study.transient);
  ASSERT_EQ(r.status, TransientResult::Status::Completed);
  EXPECT_TRUE(r.events.empty());
}

}  // namespace
}  // namespace rubdyn
