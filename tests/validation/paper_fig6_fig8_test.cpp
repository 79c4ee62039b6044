// Paper claims, Figs. 6-8 (blade loss at constant speed, casing as a radial gap of 0.2 in,
// k = 5e5 lbf/in; 2 % structural damping assumed, the paper gives none), checked on the
// committed studies examples/paper/fig6_*.toml and fig7_*.toml:
// - Fig. 6 (μ = 0): the orbits are contained and largest at 8000 rpm;
// - Figs. 7-8 (μ = 0.1): the motion is less regular than without friction — measured as the
//   share of the response's mean square away from 1× per rev, which must grow with friction.
// The computation is the validation library's (rubdyn/validation/paper_fig6_fig8.hpp).
#include <fmt/format.h>
#include <gtest/gtest.h>

#include "rubdyn/validation/paper_fig6_fig8.hpp"
#include "support/validation_inputs.hpp"

namespace rubdyn {
namespace {

using validation::ClaimStatus;

TEST(PaperFig6, OrbitsContainedAndLargestAt8000rpm) {
  const validation::Fig6Measurement m = validation::measure_fig6(test::validation_inputs());
  const auto& r = m.at;
  for (std::size_t k = 0; k < 4; ++k) {
    const int rpm = 2000 * static_cast<int>(k + 1);
    fmt::print("Fig. 6 {} rpm: peak {:.3f} in, max penetration {:.3f} in, async share {:.4f}\n",
               rpm, r[k].peak, r[k].max_penetration, r[k].asynchronous);
    // Contained: bounded (no divergence, the study's 20 in limit is never reached).
    EXPECT_EQ(r[k].status, TransientResult::Status::Completed) << rpm;
  }
  for (std::size_t k = 0; k < 3; ++k) EXPECT_GT(r[3].peak, r[k].peak);  // largest at 8000 rpm
  // Measured 0.274 / 0.482 / 0.901 / 2.011 in. "Contained" in the sense of within the casing
  // does not hold above 2000 rpm for our stand-in: the linear casing spring lets the disk
  // penetrate 0.28 / 0.70 / 1.81 in at 4000 / 6000 / 8000 rpm (the paper's rotor is stiffer
  // than its casing springs; ours meets k = 5e5 lbf/in at a penetration of its own order).
  EXPECT_LT(r[0].max_penetration, 0.5 * 0.2);
  EXPECT_GT(r[3].max_penetration, 0.2);

  const auto claims = validation::fig6_claims(m);
  ASSERT_EQ(claims.size(), 2u);
  EXPECT_TRUE(claims[0].passed);
  EXPECT_EQ(claims[0].status, ClaimStatus::Reproduced);
  EXPECT_TRUE(claims[1].passed);
  EXPECT_EQ(claims[1].status, ClaimStatus::NotReproduced);
}

TEST(PaperFig8, FrictionMakesTheMotionIrregularAboveAThresholdAndUnboundedBeyondAnother) {
  // At 6000 rpm. Measured asynchronous shares over 0.25-0.5 s: μ = 0: 0.083 (the start
  // transient's free whirl, 2 % damping), 0.005: 0.038, 0.01: 0.037, 0.02: 0.890. The claim
  // "less regular with friction" hinges on friction vs damping: small friction damps the free
  // whirl (more regular than without friction); above μ ≈ 0.016 a backward whirl takes
  // over (irregular), and above μ ≈ 0.031 it grows without bound on the linear casing spring
  // (theory.md §8.1) — the committed μ = 0.1 study hits its 20 in limit. Both thresholds by
  // bisection.
  const validation::Fig8Measurement m = validation::measure_fig8(test::validation_inputs());
  std::vector<double> share;
  for (std::size_t k = 0; k < m.at.size(); ++k) {
    fmt::print("Fig. 8 6000 rpm, mu = {}: peak {:.3f} in, async share {:.4f}\n", m.friction[k],
               m.at[k].peak, m.at[k].asynchronous);
    EXPECT_EQ(m.at[k].status, TransientResult::Status::Completed) << m.friction[k];
    share.push_back(m.at[k].asynchronous);
  }
  EXPECT_LT(share[1], share[0]);  // below the threshold: friction regularises
  EXPECT_LT(share[2], share[0]);
  EXPECT_GT(share[3], 5 * share[0]);  // above it: mostly away from 1× per rev
  EXPECT_EQ(m.paper.status, TransientResult::Status::Diverged);  // μ = 0.1, as committed
  fmt::print("Fig. 8 6000 rpm: irregular from mu = {:.4f}-{:.4f}; unbounded from {:.4f}-{:.4f}\n",
             m.regular, m.irregular, m.bounded, m.unbounded);
  EXPECT_LT(m.irregular, m.bounded);  // irregular and bounded between the two thresholds
  EXPECT_LT(m.unbounded - m.bounded, 0.002);
  EXPECT_LT(m.unbounded, 0.1);  // the paper's μ = 0.1 is past it for our stand-in

  const auto claims = validation::fig8_claims(m);
  ASSERT_EQ(claims.size(), 1u);
  EXPECT_TRUE(claims[0].passed);
  EXPECT_EQ(claims[0].status, ClaimStatus::NotReproduced);
}

}  // namespace
}  // namespace rubdyn
