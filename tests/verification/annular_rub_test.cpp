// Jeffcott rotor in a rigid casing modelled by the radial gap: the steady synchronous full annular
// rub against its closed form. With z = r e^{i(Ωt − φ)} in contact (r > g), N = k_c (r − g) and the
// contact force −N (1 + iμ) e_r (friction against the forward spin), the equation of motion
// m z̈ + c ż + k z = U Ω² e^{iΩt} − N (1 + iμ) e_r gives
//   |(A r − C) + i (B r − D)| = U Ω²,  A = k − mΩ² + k_c, B = cΩ + μ k_c, C = k_c g, D = μ k_c g,
// a quadratic in r (Black 1968; Choy & Padovan 1987; Muszynska, Rotordynamics, 2005, ch. 5), with
// the phase φ = atan2(B r − D, A r − C). The transient must settle on the stable root. The
// closed form, its 4×4 stability and the runs are the validation library's
// (rubdyn/validation/annular_rub.hpp), measured once for both tests.
#include <gtest/gtest.h>

#include <memory>

#include "rubdyn/analysis/rub_stability.hpp"
#include "rubdyn/core/error.hpp"
#include "rubdyn/elements/rigid_disk.hpp"
#include "rubdyn/elements/spring_damper.hpp"
#include "rubdyn/interaction/gap_ring.hpp"
#include "rubdyn/interaction/radial_gap.hpp"
#include "rubdyn/validation/annular_rub.hpp"
#include "support/test_models.hpp"
#include "support/validation_inputs.hpp"

namespace rubdyn {
namespace {

class FullAnnularRub : public ::testing::Test {
 protected:
  static void SetUpTestSuite() {
    measured_ = std::make_unique<validation::AnnularRubMeasurement>(
        validation::measure_annular_rub(test::validation_inputs()));
  }
  static void TearDownTestSuite() { measured_.reset(); }
  static const validation::AnnularRubMeasurement& m() { return *measured_; }
  static void expect_claim(std::size_t k) {
    const auto claims = validation::annular_rub_claims(*measured_);
    ASSERT_EQ(claims.size(), 2u);
    EXPECT_TRUE(claims[k].passed);
    EXPECT_EQ(claims[k].status, validation::ClaimStatus::Reproduced);
  }

 private:
  static std::unique_ptr<validation::AnnularRubMeasurement> measured_;
};
std::unique_ptr<validation::AnnularRubMeasurement> FullAnnularRub::measured_;

TEST_F(FullAnnularRub, StableRubsMatchTheClosedFormAndUnstableOnesAreNotSettledOn) {
  // Below the free critical speed (ωn = 316 rad/s) at Ω = 250 rad/s the free orbit U Ω²/|k − mΩ² +
  // icΩ| = 3.3e-4 m exceeds the clearance 1e-4 m, so the rotor rubs. Where the closed-form rub is
  // stable the transient settles on it: circular (radial displacement constant to 1e-3) and at
  // the closed-form radius to 1e-4 (Newmark's (Ωh)²/12 = 2e-6 and the 1e-7 residue of the start
  // transient). Where it is unstable — friction strong enough to feed a backward whirl — the run
  // must not settle on it (spread over 10 % of the radius). Both cases occur: the threshold lies
  // between μ = 0.05 and μ = 0.1 for this rotor (μ ≈ 0.084 by bisection on the eigenvalues).
  int stable = 0, unstable = 0;
  ASSERT_EQ(m().transients.size(), 4u);
  for (const auto& c : m().transients) {
    SCOPED_TRACE(::testing::Message() << "mu = " << c.mu);
    ASSERT_EQ(c.roots.size(), 1u) << "one contact solution expected";
    EXPECT_LT(c.stability.equilibrium_residual, 1e-6);  // it is the equilibrium
    EXPECT_EQ(c.settled.status, TransientResult::Status::Completed);
    const auto [radius, spread] = std::pair{c.settled.radius, c.settled.spread};
    if (c.stability.stable) {
      ++stable;
      EXPECT_NEAR(radius, c.roots[0], 1e-4 * c.roots[0]);
      EXPECT_LT(spread, 1e-3 * radius) << "not a circular synchronous rub";
    } else {
      ++unstable;
      EXPECT_GT(spread, 0.1 * c.roots[0]) << "settled on an unstable orbit";
    }
  }
  EXPECT_EQ(stable, 3);
  EXPECT_EQ(unstable, 1);
  expect_claim(0);
}

TEST_F(FullAnnularRub, RubStabilityAnalysisMatchesTheClosedFormAndItsThreshold) {
  // rub_stability (the full 6-DOF-per-node model linearised in the rotor frame with the gap's
  // analytic tangents) against the library's independent 4×4 analysis of the closed form: the
  // steady radius to 1e-9 (both exact: Newton to 1e-10 of the force), the phase of the orbit, and
  // the friction threshold by bisection on each, to 1e-4 (the bisection's width).
  ASSERT_EQ(m().analysed.size(), 3u);
  for (const auto& a : m().analysed) {
    SCOPED_TRACE(::testing::Message() << "mu = " << a.mu);
    EXPECT_NEAR(a.radius, a.closed_radius, 1e-9 * a.closed_radius);
    EXPECT_EQ(a.contacts, 1);
    // The orbit lags the unbalance by φ = atan2(B r − D, A r − C).
    EXPECT_NEAR(a.phase, a.closed_phase, 1e-9);
    EXPECT_EQ(a.stable, a.closed_stable) << a.radius;
  }
  EXPECT_LT(m().worst_equilibrium_residual, 1e-6);  // the closed forms are the equilibria
  EXPECT_NEAR(m().threshold, m().closed_threshold, 1e-4);
  EXPECT_NEAR(m().threshold, 0.084, 0.001);  // the value quoted above
  expect_claim(1);
}

TEST(RubStabilityInput, FreeAxialAndTorsionalMotionsAreNotCalledGrowing) {
  // The Jeffcott rub without friction (stable: the threshold is μ ≈ 0.084) on a disk held only
  // laterally and in tilt, the way ROSS writes a rotor: nothing restrains uz or rz. Their
  // rigid-body roots ±ε (+7e-6 1/s) used to make it "unstable"; they are not growth.
  const validation::JeffcottRub p;
  SupportCoefficients s;
  s.stiffness(0, 0) = s.stiffness(1, 1) = p.k;
  s.damping(0, 0) = s.damping(1, 1) = p.c;
  s.stiffness(3, 3) = s.stiffness(4, 4) = p.k;
  const RotorModel model("disk on lateral springs", UnitSystem::SI, {{1, 0.0}},
                         {std::make_shared<RigidDisk>(0, DiskProperties{p.m, 0.02, 0.01}),
                          std::make_shared<SpringDamper>(0, s)},
                         NoDamping{});
  const LinearRotorSystem linear = build_linear_system(model);
  LoadSet loads;
  loads.unbalances.push_back({0, p.u, 0.0, 0.0});
  RadialGapParameters gp;
  gp.clearance = p.g;
  gp.stiffness = p.kc;
  const RubStability r = rub_stability(
      linear, loads, {std::make_shared<RadialGap>("casing", 0, std::nullopt, gp)}, 250.0);
  EXPECT_EQ(r.contacts, 1);
  EXPECT_TRUE(r.stable()) << r.critical;
  // The critical root is an elastic one (the undamped tilt, Re λ ≈ 0), not a free motion's ±ε.
  EXPECT_GT(std::abs(r.critical), 1.0) << r.critical;
}

TEST(RubStabilityInput, RefusesInteractionsThatDoNotTurnWithTheRotor) {
  // A ring of fixed gap elements or friction that changes in time make the rub periodic in the
  // rotor frame: no equilibrium to linearise about, so an error, not a number.
  const validation::JeffcottRub p;
  const RotorModel model = test::disk_on_springs(p.m, 0.02, 0.01, p.k, p.c, p.k);
  const LinearRotorSystem linear = build_linear_system(model);
  LoadSet loads;
  loads.unbalances.push_back({0, p.u, 0.0, 0.0});
  GapRingParameters ring;
  ring.count = 8;
  ring.opening = p.g;
  ring.closed_stiffness = GapRingParameters::closed_stiffness_for_radial(p.kc, 8);
  EXPECT_THROW(rub_stability(linear, loads, {std::make_shared<GapRing>("ring", 0, ring)}, 250.0),
               ModelError);
  RadialGapParameters gp;
  gp.clearance = p.g;
  gp.stiffness = p.kc;
  gp.friction = PiecewiseLinear({0.0, 1.0}, {0.0, 0.1});
  EXPECT_THROW(rub_stability(linear, loads,
                             {std::make_shared<RadialGap>("casing", 0, std::nullopt, gp)}, 250.0),
               ModelError);
}

}  // namespace
}  // namespace rubdyn
