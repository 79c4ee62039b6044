// Paper claims, Fig. 3 (spin-down from full speed to rest at 1.0 s, clearance 0.4 in, μ = 0):
// the radial gap (NLRGAP) and rings of 4, 8 and 32 gap elements (CGAP, KA = 4k/N: matched to
// the gap "for a zero gap condition") give identical responses until first contact; the rings
// of 8 and 32 follow the gap's trajectory with slightly larger amplitude; the ring of 4 deviates
// most and oscillates more. Checked on the committed studies examples/paper/fig3_*.toml (full
// speed 2000 rpm and k = 5e5 lbf/in calibrated to the paper's 0.05 in overshoot of the gap);
// the computation is the validation library's (rubdyn/validation/paper_fig3.hpp).
#include <gtest/gtest.h>

#include "rubdyn/validation/paper_fig3.hpp"
#include "support/validation_inputs.hpp"

namespace rubdyn {
namespace {

using validation::ClaimStatus;

TEST(PaperFig3, IdenticalUntilContactThenRingsLargerAndFourOscillatesMost) {
  const validation::Fig3Measurement m = validation::measure_fig3(test::validation_inputs());
  const auto& gap = m.gap;
  const auto& [r4, r8, r32] = m.rings;
  EXPECT_EQ(gap.status, TransientResult::Status::Completed);
  for (const auto* r : {&r4, &r8, &r32}) EXPECT_EQ(r->status, TransientResult::Status::Completed);
  ASSERT_TRUE(m.same_times);
  // Identical until first contact: the same linear system, integrated with the same steps, sees
  // no force from any casing model before the gap closes — exactly equal.
  ASSERT_GT(m.first_contact, 0.0);
  ASSERT_EQ(m.differing_before_contact, 0u);
  // Measured: first contact 15 ms (the paper's 0.08 s: our sudden unbalance loads the rotor at
  // once); peaks gap 0.454, ring 4 0.472, ring 8 0.483, ring 32 0.483 in.
  EXPECT_NEAR(gap.peak - 0.4, 0.05, 0.01);  // the calibration: 0.05 in overshoot
  // 8 and 32 follow the gap "with slightly larger amplitude": larger, by less than 10 %.
  for (const auto* r : {&r8, &r32}) {
    EXPECT_GT(r->peak, gap.peak);
    EXPECT_LT(r->peak, 1.10 * gap.peak);
  }
  // The ring of 4 oscillates more: total variation of the radius 13.7 in vs 11.6 (8), 9.3 (32),
  // 9.0 (gap).
  for (const auto* r : {&gap, &r8, &r32}) EXPECT_GT(r4.total_variation, 1.1 * r->total_variation);
  // "4 deviates most" does NOT hold for our stand-in on the radius: rms deviation from the gap
  // 0.032 (4) vs 0.049 (8) and 0.049 (32) in; largest deviation 0.13 vs 0.22 and 0.22 in. It
  // hinges on the matching KA = 4k/N, exact only at zero opening (theory.md §6.3): with the
  // 0.4 in opening, rings of many elements tend to a softer law ∝ δ^1.5, not to the gap, so 8
  // and 32 settle on a different (deeper, phase-shifted) orbit, while the 4-element ring's stiff
  // faces keep it nearer the gap's radius. Kept as a measured finding (validation/README.md).
  EXPECT_LT(m.rms_deviation[0], m.rms_deviation[1]);
  EXPECT_LT(m.rms_deviation[0], m.rms_deviation[2]);
  EXPECT_LT(m.max_deviation[0], m.max_deviation[2]);

  const auto claims = validation::fig3_claims(m);
  ASSERT_EQ(claims.size(), 2u);
  EXPECT_TRUE(claims[0].passed);
  EXPECT_EQ(claims[0].status, ClaimStatus::Reproduced);
  EXPECT_TRUE(claims[1].passed);
  EXPECT_EQ(claims[1].status, ClaimStatus::NotReproduced);
}

}  // namespace
}  // namespace rubdyn
