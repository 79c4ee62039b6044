// Rings of N gap elements and bladed disks of N blades as N grows, against the continuous radial
// gap (the interaction issue: "show the trend and explain the limit"). With KA = 4k/N (k_b for
// blades), matched "for a zero gap condition", the N → ∞ limit of the elements in contact at a
// displacement ρ beyond the opening c is not k (ρ − c) but (theory.md §6.3)
//   F(ρ) = (2k/π) [ρ Δ − c sin Δ],  Δ = arccos(c/ρ),
// softer at first contact (∝ δ^1.5) and k ρ − 4kc/π at large ρ. So the discrete models converge,
// but to a radial gap with that force law, not to the linear one: we agree with the paper that
// they never match the linear gap, and say why. Run: the reference rotor at 6000 rpm, clearance
// 0.2 in, k = 5e5 lbf/in, μ = 0, 2 % damping (examples/paper/fig6_radial_gap_6000rpm.toml),
// 0.3 s; measure: rms of the difference of the disk's radial displacement over the run,
// relative to the reference's rms radius. The runs are the validation library's
// (rubdyn/validation/discrete_limit.hpp), made once for both tests.
#include <fmt/format.h>
#include <gtest/gtest.h>

#include <memory>

#include "rubdyn/validation/discrete_limit.hpp"
#include "support/validation_inputs.hpp"

namespace rubdyn {
namespace {

using validation::ClaimStatus;

class DiscreteCasingLimit : public ::testing::Test {
 protected:
  static void SetUpTestSuite() {
    measured_ = std::make_unique<validation::DiscreteLimitMeasurement>(
        validation::measure_discrete_limit(test::validation_inputs()));
  }
  static void TearDownTestSuite() { measured_.reset(); }

  static const validation::DiscreteLimitMeasurement& m() { return *measured_; }
  static validation::ClaimResult claim(std::size_t k) {
    const auto claims = validation::discrete_limit_claims(*measured_);
    EXPECT_EQ(claims.size(), 2u);
    return claims.at(k);
  }

 private:
  static std::unique_ptr<validation::DiscreteLimitMeasurement> measured_;
};
std::unique_ptr<validation::DiscreteLimitMeasurement> DiscreteCasingLimit::measured_;

TEST_F(DiscreteCasingLimit, RingsConvergeToTheLimitLawNotToTheLinearGap) {
  EXPECT_EQ(m().incomplete_runs, 0);
  const auto& to_limit = m().ring_to_limit;
  const auto& to_gap = m().ring_to_gap;
  for (std::size_t k = 0; k < m().ring_sizes.size(); ++k)
    fmt::print(
        "ring of {:3d}: rms deviation {:.4f} from the limit law, {:.4f} from the linear gap\n",
        m().ring_sizes[k], to_limit[k], to_gap[k]);
  fmt::print("limit law vs linear gap: {:.4f}\n", m().limit_to_gap);
  // Measured 0.20, 0.060, 0.0029, 0.0007, 0.0002: from 16 elements on, each doubling divides the
  // deviation by about 4 (the ring's sum is a midpoint-like quadrature of the limit integral).
  EXPECT_LT(to_limit[4], 1e-3);
  EXPECT_GT(to_limit[2] / to_limit[3], 2.5);
  EXPECT_GT(to_limit[3] / to_limit[4], 2.5);
  for (double d : to_gap) EXPECT_GT(d, 0.3);  // never to the linear gap (0.39-0.43)
  const auto c = claim(1);
  EXPECT_TRUE(c.passed);
  EXPECT_EQ(c.status, ClaimStatus::Reproduced);
}

TEST_F(DiscreteCasingLimit, SixteenBladesBehaveAsTheContinuousDiskFourDoNot) {
  // The paper's Fig. 10 claim, with its own explanation: 16 blades are close enough to behave
  // as a continuous disk (here: the N → ∞ limit, 256 blades); 4 blades are clearly different.
  EXPECT_EQ(m().incomplete_runs, 0);
  fmt::print(
      "blades vs 256: 4: {:.4f}, 16: {:.4f}, 64: {:.4f}; 256 vs limit law {:.4f}, vs "
      "linear gap {:.4f}\n",
      m().blades4, m().blades16, m().blades64, m().blades256_to_limit, m().blades256_to_gap);
  // Measured 0.30 (4), 0.027 (16), 0.0022 (64). The blades' limit is not the ring's: a tip's
  // penetration |u + R_b e_j| − R_c grows by ρ² sin²θ / (2 R_b) off the displacement's direction
  // (0.04 in at ρ = 0.9 in), so more blades touch (256 blades vs the ring's limit law: 0.33);
  // against the linear gap 0.42.
  EXPECT_LT(m().blades16, 0.05);
  EXPECT_GT(m().blades4, 0.15);
  EXPECT_LT(m().blades64, 0.25 * m().blades16);
  EXPECT_GT(m().blades256_to_gap, 0.3);
  const auto c = claim(0);
  EXPECT_TRUE(c.passed);
  EXPECT_EQ(c.status, ClaimStatus::Reproduced);
}

}  // namespace
}  // namespace rubdyn
