// The gyroscopic moment recorded beside each interaction's load (the paper's Fig. 15): for a
// rigid disk spinning at Ω about z with tilt rates (ṙx, ṙy), the rate of change of its angular
// momentum Ip Ω ẑ' is Ip Ω (ω × ẑ) = Ip Ω (ṙy, −ṙx); the moment the gyroscopics exert on the
// disk is its opposite, (−Ip Ω ṙy, Ip Ω ṙx).
#include <gtest/gtest.h>

#include "rubdyn/io/study_reader.hpp"
#include "rubdyn/study/run.hpp"

namespace rubdyn {
namespace {

TEST(GyroscopicMoment, IsMinusTheRateOfChangeOfTheDisksAngularMomentum) {
  const Study study =
      read_study_file(std::string(RUBDYN_EXAMPLES_DIR) + "/paper/fig11_plowing_base.toml");
  Study shorter = study;
  shorter.transient.duration = 0.02;
  const TransientResult r = run(shorter);
  ASSERT_EQ(r.status, TransientResult::Status::Completed);
  ASSERT_EQ(r.probe_nodes.front(), r.interactions.front().node);  // the disk node is probed
  const double ip = 16.0;  // lbf·s²·in, the reference rotor's disk (docs/theory.md §8.1)
  const Matrix& v = r.probe_velocity.front();
  const Matrix& m = r.interactions.front().gyroscopic_moment;
  ASSERT_EQ(m.rows(), v.rows());
  double peak = 0;
  for (Index i = 0; i < m.rows(); ++i) {
    const double w = r.speed[static_cast<std::size_t>(i)];
    const double mx = -ip * w * v(i, 4), my = ip * w * v(i, 3);
    peak = std::max(peak, std::hypot(mx, my));
    // The disk's matrix holds exactly Ip: agreement to round-off.
    EXPECT_NEAR(m(i, 0), mx, 1e-12 * (std::abs(mx) + 1));
    EXPECT_NEAR(m(i, 1), my, 1e-12 * (std::abs(my) + 1));
  }
  EXPECT_GT(peak, 1.0);  // lbf·in: the disk does tilt
}

}  // namespace
}  // namespace rubdyn
