// Dry-friction backward whirl (rolling) of a Jeffcott rotor in the radial gap with slip =
// "surface", against its closed form (docs/theory.md §6.2.1; Black 1968, Crandall 1990, Jiang &
// Ulbrich 2007). A steady circular whirl z = r e^{−i|ω|t} in contact (r > g) balances, along e_r
// and e_t,
//   (m ω² − k) r = k_c (r − g),      c |ω| r = μ s k_c (r − g),      s = tanh(v / v_reg),
// with the contact-point slip v = ΩR − |ω| r. Rolling (v = 0) fixes |ω| r = ΩR, hence
//   (k + k_c) r₀² − k_c g r₀ − m (ΩR)² = 0,   ω₀ = ΩR / r₀,   and it needs μ ≥ μ* = c ω₀ / (m ω₀² −
//   k).
// With the regularised law the whirl creeps (v ≈ v_reg atanh(μ*/μ) > 0), but the threshold is μ*
// exactly: creep only lowers |ω|, and μ_needed = c|ω| / (mω² − k) grows as |ω| falls.
#include <gtest/gtest.h>

#include <cmath>

#include "rubdyn/validation/backward_whirl.hpp"
#include "support/validation_inputs.hpp"

// The closed form, the kick and the runs are the validation library's
// (rubdyn/validation/backward_whirl.hpp).

namespace rubdyn {
namespace {

using validation::friction_needed;
using validation::rolling;
using validation::SteadyWhirl;
using validation::WhirlRotor;
using validation::WhirlRun;

// The creeping whirl, which must exist above the threshold.
SteadyWhirl creeping_whirl(const WhirlRotor& p, double mu) {
  const validation::CreepingWhirl c = validation::creeping(p, mu);
  EXPECT_TRUE(c.exists) << "no steady whirl below the threshold";
  return c.whirl;
}

TEST(BackwardWhirl, ClosedFormThresholdOfTheTestRotor) {
  // The rolling orbit satisfies both balances (round-off, 1e-9), and μ* read as "friction carries
  // the damping force", c ω₀ r₀ / N₀, agrees with c ω₀ / (m ω₀² − k). The creeping whirl at 1.3 μ*
  // turns slower and so needs more friction — by (mω² + k)/(mω² − k) = 2.4 times its frequency
  // shift 0.42 v/ΩR ≈ 4e-4, i.e. 1e-3 (tolerance 2e-3): the threshold does not move with v_reg.
  const WhirlRotor p;
  const SteadyWhirl roll = rolling(p);
  const double n0 = p.kc * (roll.radius - p.g);
  EXPECT_NEAR(roll.frequency * roll.radius, p.surface_speed(), 1e-12);
  EXPECT_NEAR((p.m * roll.frequency * roll.frequency - p.k) * roll.radius, n0, 1e-9 * n0);
  EXPECT_GT(n0, 0.0) << "rolling needs |ω| > ω_n";
  const double mu_star = friction_needed(p, roll.frequency);
  EXPECT_NEAR(p.c * roll.frequency * roll.radius / n0, mu_star, 1e-9 * mu_star);
  const SteadyWhirl creep = creeping_whirl(p, 1.3 * mu_star);
  EXPECT_LT(creep.frequency, roll.frequency);
  EXPECT_GT(friction_needed(p, creep.frequency), mu_star);
  EXPECT_NEAR(friction_needed(p, creep.frequency), mu_star, 2e-3 * mu_star);
}

// Sustained rolling at μ > μ*: backward and in contact at every sample of the window, circular,
// at the creeping closed form to 1e-3 in frequency (period error 5e-5) and 1e-4 in radius (the
// start lies ≤ 1.1e-3 of r off the creeping orbit and is damped by ≥ e^{−3} before the window),
// and at the rolling ω₀ to 2e-3 (the creep lowers |ω| by 0.42 v/ΩR, v/ΩR = 1e-3 atanh(μ*/μ) ≤
// 1.9e-3 for μ ≥ 1.05 μ*: ≤ 8e-4, theory.md §6.2.1).
void expect_sustained(const WhirlRotor& p, double mu, const WhirlRun& w) {
  const SteadyWhirl roll = rolling(p), creep = creeping_whirl(p, mu);
  EXPECT_EQ(w.status, TransientResult::Status::Completed);
  ASSERT_GT(w.samples, 1000);
  EXPECT_EQ(w.backward, w.samples) << "whirl not backward throughout";
  EXPECT_EQ(w.in_contact, w.samples) << "contact lost";
  EXPECT_GT(w.r_min, p.g);
  EXPECT_NEAR(w.frequency, -creep.frequency, 1e-3 * creep.frequency);
  EXPECT_NEAR(w.frequency, -roll.frequency, 2e-3 * roll.frequency);
  EXPECT_NEAR(0.5 * (w.r_min + w.r_max), creep.radius, 1e-4 * creep.radius);
  EXPECT_LT(w.r_max - w.r_min, 1e-4 * creep.radius) << "not a circular whirl";
  EXPECT_TRUE(validation::is_sustained(p, mu, w));
}

// Collapse at μ < μ*: the last contact comes before the window, and in it the rotor is the free
// damped Jeffcott rotor — whirling backward at ω_d = √(k/m − (c/2m)²) = 315.8 rad/s, not at the
// rolling ≈ 496 rad/s (1e-3: period error 2e-5, a forward remnant only wobbles the phase), its
// radius shrinking as e^{−(c/2m)Δt} (isotropic damping; 2 % for that wobble), far inside g.
void expect_collapsed(const WhirlRotor& p, const WhirlRun& w) {
  EXPECT_EQ(w.status, TransientResult::Status::Completed);
  ASSERT_GT(w.samples, 1000);
  EXPECT_GE(w.last_contact, 0.0) << "the kick starts in contact";
  EXPECT_LT(w.last_contact, 0.2);
  EXPECT_EQ(w.in_contact, 0);
  const double sigma = p.c / (2 * p.m), wd = std::sqrt(p.k / p.m - sigma * sigma);
  EXPECT_NEAR(w.frequency, -wd, 1e-3 * wd);
  EXPECT_NEAR(w.r_last / w.r_first, std::exp(-sigma * w.window),
              2e-2 * std::exp(-sigma * w.window));
  EXPECT_LT(w.r_max, 0.5 * p.g);
  EXPECT_TRUE(validation::has_collapsed(p, w));
}

double threshold(const WhirlRotor& p) { return validation::rolling_threshold(p); }

TEST(BackwardWhirl, RollingWhirlIsSustainedAboveTheThreshold) {
  // μ = 1.3 μ*: the friction carries the damping force c|ω|r with s = 0.77 of μN to spare.
  const WhirlRotor p;
  const double mu = 1.3 * threshold(p);
  expect_sustained(p, mu, validation::run_whirl(p, mu));
}

TEST(BackwardWhirl, RollingWhirlCollapsesBelowTheThreshold) {
  // μ = 0.7 μ*: friction cannot carry c|ω|r, the whirl slips, shrinks and leaves the casing.
  const WhirlRotor p;
  expect_collapsed(p, validation::run_whirl(p, 0.7 * threshold(p)));
}

TEST(BackwardWhirl, ThresholdIsSharpToFivePercent) {
  // The same kick at 1.05 μ* and 0.95 μ*: the closed form's μ* separates the two behaviours to
  // within 5 % (a scan measured rolling at 1.02 μ* and the last contact at 0.17 s at 0.98 μ*).
  const validation::BackwardWhirlMeasurement m =
      validation::measure_backward_whirl(test::validation_inputs());
  const WhirlRotor p;
  EXPECT_EQ(m.threshold, threshold(p));
  expect_sustained(p, 1.05 * m.threshold, m.above);
  expect_collapsed(p, m.below);
  const auto claims = validation::backward_whirl_claims(m);
  ASSERT_EQ(claims.size(), 1u);
  EXPECT_TRUE(claims[0].passed);
  EXPECT_EQ(claims[0].status, validation::ClaimStatus::Reproduced);
}

}  // namespace
}  // namespace rubdyn
