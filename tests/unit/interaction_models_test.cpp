// Interaction models (theory.md §6): analytic tangents against central finite differences, and
// forces at prescribed states computed by hand from the paper's equations (P1)–(P19).
#include <gtest/gtest.h>

#include <cmath>
#include <numbers>

#include "rubdyn/core/error.hpp"
#include "rubdyn/interaction/bladed_disk.hpp"
#include "rubdyn/interaction/casing_coupled.hpp"
#include "rubdyn/interaction/contact_law.hpp"
#include "rubdyn/interaction/gap_ring.hpp"
#include "rubdyn/interaction/radial_gap.hpp"
#include "rubdyn/interaction/squeeze_film_damper.hpp"
#include "support/tangent_check.hpp"

namespace rubdyn {
namespace {

using test::expect_tangents_match;

constexpr double kPi = std::numbers::pi;

// The tangent checks' 16-blade disk: R_b = 10, R_c = 10.2, k = 5e5 per blade, an offset casing,
// with the 30° plowing force or friction 0.1; and the state they take it at (blades in contact).
BladedDiskParameters sixteen_blades(bool plowing) {
  BladedDiskParameters p;
  p.blades = 16;
  p.blade_phase = 0.05;
  p.tip_radius = 10.0;
  p.casing_radius = 10.2;
  p.stiffness = 5e5;
  p.casing_offset = Eigen::Vector2d(0.01, -0.02);
  if (plowing) {
    p.plowing = true;
    p.plow = {1e-4, 2.0, kPi / 6, true};  // γ₀ = 30°: both the axial and circumferential parts
  } else {
    p.friction = PiecewiseLinear(0.1);
  }
  return p;
}

void expect_disk_tangents_match(const BladedDiskParameters& p, double twist_rate) {
  const BladedDisk disk("disk", 0, p);
  Vector q(6), v(6);
  q << 0.21, 0.17, 0.001, 0.002, -0.001, 0.0;
  v << 2.0, -3.0, 0.1, 0.5, -0.7, twist_rate;
  expect_tangents_match(disk, {0, 0.37, 900.0, 0}, q, v, 0.2, 1.0);
}

TEST(RadialGap, ForceByHandAndFrictionAgainstSpin) {
  RadialGapParameters p;
  p.clearance = 0.2;
  p.stiffness = 5e5;
  p.friction = PiecewiseLinear(0.1);
  const RadialGap gap("gap", 0, std::nullopt, p);
  ForceContribution c;
  Vector q(2), v = Vector::Zero(2);
  q << 0.25, 0.0;  // δ = 0.05 along +x: e_r = (1, 0), e_t = (0, 1)
  gap.evaluate({0, 0, 600, 0}, q, v, c);
  EXPECT_NEAR(c.force[0], -5e5 * 0.05, 1e-9);
  EXPECT_NEAR(c.force[1], -0.1 * 5e5 * 0.05, 1e-9);  // opposes the spin direction e_t
  EXPECT_EQ(c.contacts, 1);
  EXPECT_NEAR(c.max_penetration, 0.05, 1e-15);
  q << 0.1, 0.1;  // inside the clearance: no force
  gap.evaluate({0, 0, 600, 0}, q, v, c);
  EXPECT_FALSE(c.active);
  EXPECT_EQ(c.force.norm(), 0.0);
}

TEST(RadialGap, NoFrictionAgainstSpinAtRest) {
  // Friction that opposes the spin needs spin: at Ω = 0 (a static start) only the normal force.
  RadialGapParameters p;
  p.clearance = 0.2;
  p.stiffness = 5e5;
  p.friction = PiecewiseLinear(0.1);
  const RadialGap gap("gap", 0, std::nullopt, p);
  ForceContribution c;
  Vector q(2), v = Vector::Zero(2);
  q << 0.25, 0.0;
  gap.evaluate({0, 0, 0.0, 0}, q, v, c);
  EXPECT_NEAR(c.force[0], -5e5 * 0.05, 1e-9);
  EXPECT_EQ(c.force[1], 0.0);
}

TEST(RadialGap, TangentsMatchFiniteDifferences) {
  Vector q(2), v(2);
  q << 0.19, -0.13;
  v << 3.0, 7.0;
  for (auto slip : {RadialGapParameters::Slip::Spin, RadialGapParameters::Slip::Surface}) {
    RadialGapParameters p;
    p.clearance = 0.2;
    p.stiffness = 5e5;
    p.friction = PiecewiseLinear(0.1);
    p.slip = slip;
    p.radius = 10.0;
    p.regularization_velocity = 50.0;
    const RadialGap gap("gap", 0, std::nullopt, p);
    Vector q3(3), v3(3);  // ux, uy, rz (the friction torque at R > 0; ṙz enters the slip)
    q3 << q, 0.0;
    v3 << v, 0.8;
    expect_tangents_match(gap, {0, 0.3, 5.0, 0}, q3, v3, 0.2, 10.0);
  }
}

TEST(RadialGap, TableAndCaseNodeTangents) {
  RadialGapParameters p;
  p.clearance = 0.1;
  p.force_table = PiecewiseLinear({0.0, 0.05, 0.2}, {0.0, 1e4, 9e4});
  p.friction = PiecewiseLinear({0.0, 1.0}, {0.0, 0.2});
  const RadialGap gap("gap", 0, Index{1}, p);
  Vector q(4), v(4);
  q << 0.12, 0.09, 0.01, -0.02;  // rotor ux, uy, case ux, uy: relative (0.11, 0.11), δ ≈ 0.056
  v << 1.0, -2.0, 0.5, 0.3;
  expect_tangents_match(gap, {0.5, 0, 300, 0}, q, v, 0.1, 1.0);
}

TEST(RadialGap, SurfaceSlipTangentsNearRollingWithACaseNode) {
  // The backward-whirl regime: the whirl part e_t·u̇ nearly cancels ΩR, so v ≈ v_reg sits on the
  // steep part of tanh; with a moving case node the slip is relative and the torque row has
  // case columns. Rotor ux, uy, rz, then case ux, uy.
  RadialGapParameters p;
  p.clearance = 0.1;
  p.stiffness = 5e5;
  p.friction = PiecewiseLinear(0.15);
  p.slip = RadialGapParameters::Slip::Surface;
  p.radius = 10.0;
  p.regularization_velocity = 0.5;
  const RadialGap gap("gap", 0, Index{1}, p);
  Vector q(5), v(5);
  q << 0.09, 0.08, 0.0, 0.01, -0.02;  // relative (0.08, 0.10), δ ≈ 0.028
  // Relative velocity −49.7 e_t + 0.3 e_r: v = ΩR + ṙz R + e_t·u̇ = 50 + 0.2 − 49.7 = v_reg.
  const Eigen::Vector2d er = Eigen::Vector2d(0.08, 0.10).normalized(), et(-er.y(), er.x());
  const Eigen::Vector2d v_case(0.1, -0.2), v_rotor = v_case - 49.7 * et + 0.3 * er;
  v << v_rotor, 0.02, v_case;
  ForceContribution c;
  gap.evaluate({0, 0, 5.0, 0}, q, v, c);
  ASSERT_TRUE(c.active);
  // s = tanh(1) of μN: the law is on its steep part, where s′ = (1 − s²)/v_reg matters most.
  const double n = 5e5 * (std::hypot(0.08, 0.10) - 0.1);
  EXPECT_NEAR(c.dissipated_power, 0.15 * n * std::tanh(1.0) * 0.5, 1e-9 * n);
  expect_tangents_match(gap, {0, 0, 5.0, 0}, q, v, 0.1, 1.0);
}

TEST(GapRing, ForceByHandForAClosedElement) {
  GapRingParameters p;
  p.count = 4;
  p.opening = 0.4;
  p.closed_stiffness = GapRingParameters::closed_stiffness_for_radial(5e5, 4);
  EXPECT_EQ(p.closed_stiffness, 5e5);  // KA = 4k/N (docs/theory.md §6.3)
  p.friction = 0.1;
  const GapRing ring("ring", 0, p);
  ForceContribution c;
  Vector q(2), v = Vector::Zero(2);
  q << 0.45, 0.0;  // element 0 (θ = 0) closed by 0.05; element 2 (θ = π) at −0.45 stays open
  ring.evaluate({0, 0, 600, 0}, q, v, c);  // spinning: friction against spin acts
  EXPECT_EQ(c.contacts, 1);
  EXPECT_NEAR(c.force[0], -5e5 * 0.05, 1e-9);
  EXPECT_NEAR(c.force[1], -0.1 * 5e5 * 0.05, 1e-9);  // −μ F t, t = (0, 1)
}

TEST(GapRing, ZeroOpeningStiffnessIsKInEveryDirectionForEvenN) {
  // The paper's match "for a zero gap condition" (KA = 4k/N): with U0 = 0 only the elements in
  // compression act, and for even N exactly one of each opposite pair is compressed, so the
  // radial stiffness Σ KA cos²(θ_i − a) = ½ Σ_all KA cos² = N KA/4 = k in every direction a
  // (checked on 360 directions to round-off, 1e-12).
  for (int n : {4, 8, 32}) {
    GapRingParameters p;
    p.count = n;
    p.closed_stiffness = GapRingParameters::closed_stiffness_for_radial(5e5, n);
    const GapRing ring("ring", 0, p);
    for (int k = 0; k < 360; ++k) {
      const double a = 2 * kPi * (k + 0.3) / 360;
      const Eigen::Vector2d dir(std::cos(a), std::sin(a));
      ForceContribution c;
      ring.evaluate({}, 1e-6 * dir, Vector::Zero(2), c);
      EXPECT_NEAR(-dir.dot(c.d_force_d_q * dir), 5e5, 1e-12 * 5e5) << n << " elements";
    }
  }
}

TEST(GapRing, ClearanceIsAPolygonWhoseCornersReachU0OverCosPiOverN) {
  // With an opening U0 the contact boundary of the ring is the regular N-gon of inradius U0, not
  // the circle of the radial gap: midway between two elements contact starts only at
  // U0/cos(π/N) — 41 % beyond U0 for N = 4, 8 % for 8, 0.5 % for 32. This is why rings follow
  // the radial gap "with slightly larger amplitude" and never converge to it exactly for finite
  // N, and why 4 elements deviate most (docs/theory.md §6.3; checked to 1e-9 relative).
  for (int n : {4, 8, 32}) {
    GapRingParameters p;
    p.count = n;
    p.opening = 0.4;
    p.closed_stiffness = GapRingParameters::closed_stiffness_for_radial(5e5, n);
    const GapRing ring("ring", 0, p);
    const double a = kPi / n, corner = 0.4 / std::cos(kPi / n);
    const Eigen::Vector2d dir(std::cos(a), std::sin(a));
    ForceContribution inside, outside;
    ring.evaluate({}, (1 - 1e-9) * corner * dir, Vector::Zero(2), inside);
    ring.evaluate({}, (1 + 1e-9) * corner * dir, Vector::Zero(2), outside);
    EXPECT_FALSE(inside.active) << n;
    EXPECT_TRUE(outside.active) << n;
    EXPECT_EQ(outside.contacts, 2) << n;  // the two neighbours close together
  }
}

TEST(GapRing, ManyElementsConvergeToADifferentLawThanTheRadialGap) {
  // With an opening U0, a ring of N → ∞ elements matched as the paper does (KA = 4k/N) gives the
  // mean radial force (2k/π)[(U0 + δ) Δ − U0 sin Δ], Δ = arccos(U0/(U0 + δ)) (the continuum of
  // elements within ±Δ of the displacement is closed): about (8√2/3π) k δ^{3/2}/√U0 at first
  // contact, not the radial gap's k δ. Checked with N = 4000 elements to 1e-3, at δ = U0/4 where
  // it is 52 % of k δ. This, more than the polygon corners, is why rings never match the
  // radial gap exactly (and are softer at first contact).
  const double k = 5e5, u0 = 0.4, delta = 0.1;
  GapRingParameters p;
  p.count = 4000;
  p.opening = u0;
  p.closed_stiffness = GapRingParameters::closed_stiffness_for_radial(k, p.count);
  const GapRing ring("ring", 0, p);
  ForceContribution c;
  const double a = 0.1234;
  ring.evaluate({}, (u0 + delta) * Eigen::Vector2d(std::cos(a), std::sin(a)), Vector::Zero(2), c);
  const double radial = -c.force.dot(Eigen::Vector2d(std::cos(a), std::sin(a)));
  const double span = std::acos(u0 / (u0 + delta));
  const double want = 2 * k / kPi * ((u0 + delta) * span - u0 * std::sin(span));
  EXPECT_NEAR(radial, want, 1e-3 * want);
  EXPECT_NEAR(want / (k * delta), 0.52, 0.01);
}

TEST(GapRing, TangentsMatchFiniteDifferences) {
  GapRingParameters p;
  p.count = 8;
  p.start_angle = 0.1;
  p.opening = 0.2;
  p.closed_stiffness = 2e5;
  p.open_stiffness = 10.0;
  p.friction = 0.1;
  const GapRing ring("ring", 0, p);
  Vector q(2), v(2);
  q << 0.23, 0.05;
  v << 1.0, 2.0;
  expect_tangents_match(ring, {0, 0, 600, 0}, q, v, 0.2, 1.0);
}

TEST(CasingOffset, RadialGapAndRingCloseAroundTheOffsetCentre) {
  // A casing centred at c = (0.1, −0.05): the radial gap and the ring read u − c, so the force
  // at c + u' is the centred element's force at u', tangents included, and the clearance
  // outline moves with the centre.
  const Eigen::Vector2d centre(0.1, -0.05);
  RadialGapParameters gp;
  gp.clearance = 0.2;
  gp.stiffness = 5e5;
  gp.friction = PiecewiseLinear(0.1);
  RadialGapParameters shifted_gp = gp;
  shifted_gp.casing_offset = centre;
  GapRingParameters rp;
  rp.count = 8;
  rp.opening = 0.2;
  rp.closed_stiffness = 2e5;
  rp.open_stiffness = 10.0;
  rp.friction = 0.1;
  GapRingParameters shifted_rp = rp;
  shifted_rp.casing_offset = centre;
  const RadialGap gap("gap", 0, std::nullopt, gp), shifted_gap("gap", 0, std::nullopt, shifted_gp);
  const GapRing ring("ring", 0, rp), shifted_ring("ring", 0, shifted_rp);
  Vector u(2), v(2);
  u << 0.23, 0.05;
  v << 1.0, 2.0;
  const Vector shifted_u = u + centre;
  const KinematicState spin{0, 0, 600, 0};
  for (const auto& [centred, offset] :
       {std::pair<const ForceElement*, const ForceElement*>{&gap, &shifted_gap},
        {&ring, &shifted_ring}}) {
    ForceContribution a, b;
    centred->evaluate(spin, u, v, a);
    offset->evaluate(spin, shifted_u, v, b);
    ASSERT_TRUE(a.active);
    EXPECT_EQ(b.contacts, a.contacts) << centred->kind();
    EXPECT_LT((b.force - a.force).norm(), 1e-9 * a.force.norm()) << centred->kind();
    EXPECT_LT((b.d_force_d_q - a.d_force_d_q).norm(), 1e-9 * a.d_force_d_q.norm());
    EXPECT_NEAR(b.max_penetration, a.max_penetration, 1e-15);
    expect_tangents_match(*offset, spin, shifted_u, v, 0.2, 1.0);
    const auto outline = centred->clearance_outline(), moved = offset->clearance_outline();
    ASSERT_EQ(outline.size(), moved.size());
    for (std::size_t i = 0; i < outline.size(); ++i)
      EXPECT_LT((moved[i] - outline[i] - centre).norm(), 1e-15);
  }
  // The gap closes 0.2 from the offset centre: at (0.3, −0.05) it just touches, beyond it pushes.
  Vector rest(2);
  rest << 0.3, -0.05;
  ForceContribution c;
  shifted_gap.evaluate(spin, rest, Vector::Zero(2), c);
  EXPECT_FALSE(c.active);  // |(0.3, −0.05) − (0.1, −0.05)| = 0.2 (up to round-off)
  rest[0] = 0.31;
  shifted_gap.evaluate(spin, rest, Vector::Zero(2), c);
  EXPECT_NEAR(c.max_penetration, 0.01, 1e-12);
}

TEST(BladedDisk, OneBladeForcesAndTorqueByHand) {
  // β = 0, disk centre moved e = 0.25 along +x: tip at (R_b + e, 0), r_p = R_b + e − R_c (P4).
  BladedDiskParameters p;
  p.blades = 1;
  p.tip_radius = 10.0;
  p.casing_radius = 10.2;
  p.stiffness = 5e5;
  p.friction = PiecewiseLinear(0.1);
  const BladedDisk disk("disk", 0, p);
  Vector q = Vector::Zero(6), v = Vector::Zero(6);
  q[0] = 0.25;
  ForceContribution c;
  disk.evaluate({0, 0, 600, 0}, q, v, c);
  const double rp = 10.0 + 0.25 - 10.2;
  EXPECT_NEAR(c.force[0], -5e5 * rp, 1e-8);               // radial −k r_p e_r (P18)
  EXPECT_NEAR(c.force[1], -0.1 * 5e5 * rp, 1e-8);         // friction −μ k r_p e_t, opposing spin
  EXPECT_NEAR(c.force[5], -0.1 * 5e5 * rp * 10.0, 1e-7);  // braking torque about z
  EXPECT_NEAR(c.max_penetration, rp, 1e-12);
}

TEST(BladedDisk, PlowingForceAndMomentsByHand) {
  // D = 1e-4 lbf·s²/in⁴ (the consistent density unit, theory.md §6.5), Ω = 9000 rpm, R_b = 10 in,
  // chord 2 in, r_p = 0.05 in, γ₀ = 30°, β = 0, no vibratory incidence:
  // f = D V² γ₀ c r_p (P5) with V = Ω R_b and γ₀ in radians; f_t = f sin γ₀ against rotation:
  // (f_x, f_y) = f_t (sin β, −cos β) (P14, P15); f_a = f cos γ₀ (+z); M_ry = −f_a R_b cos β (P17).
  BladedDiskParameters p;
  p.blades = 1;
  p.tip_radius = 10.0;
  p.casing_radius = 10.2;
  p.stiffness = 5e5;
  p.plowing = true;
  p.plow = {1e-4, 2.0, kPi / 6, false};
  const BladedDisk disk("disk", 0, p);
  Vector q = Vector::Zero(6), v = Vector::Zero(6);
  q[0] = 0.25;
  const double w = 9000 * 2 * kPi / 60, V = w * 10.0, rp = 0.05;
  const double f = 1e-4 * V * V * (kPi / 6) * 2.0 * rp;  // ≈ 465 lbf
  ForceContribution c;
  disk.evaluate({0, 0, w, 0}, q, v, c);
  EXPECT_NEAR(c.force[0], -5e5 * rp, 1e-6);
  EXPECT_NEAR(c.force[1], -f * std::sin(kPi / 6), 1e-9 * f);
  EXPECT_NEAR(c.force[2], f * std::cos(kPi / 6), 1e-9 * f);
  EXPECT_NEAR(c.force[3], 0.0, 1e-9 * f);  // M_rx = f_a R_b sin β = 0 at β = 0
  EXPECT_NEAR(c.force[4], -f * std::cos(kPi / 6) * 10.0, 1e-9 * f * 10);
  EXPECT_NEAR(disk.blade_contacts({0, 0, w, 0}, q, v)[0].plowing_force, f, 1e-9 * f);
}

TEST(BladedDisk, WithoutTheAxialPartOnlyTheCircumferentialPlowingForceRemains) {
  // axial_force = false drops f cos γ₀ and its moments, at every state, and nothing else.
  BladedDiskParameters p;
  p.blades = 5;
  p.tip_radius = 10.0;
  p.casing_radius = 10.2;
  p.stiffness = 5e5;
  p.plowing = true;
  p.plow = {1e-4, 2.0, kPi / 6, true};
  const BladedDisk with("disk", 0, p);
  p.plow.axial_force = false;
  const BladedDisk without("disk", 0, p);
  Vector q(6), v(6);
  q << 0.3, -0.1, 0.01, 1e-3, -2e-3, 0.0;
  v << 5.0, 3.0, 0.2, 0.5, -0.3, 0.1;
  ForceContribution a, b;
  const KinematicState state{0, 0.4, 900, 0};
  with.evaluate(state, q, v, a);
  without.evaluate(state, q, v, b);
  ASSERT_GT(a.contacts, 0);
  EXPECT_GT(std::abs(a.force[2]), 1.0);  // the axial force is there with it
  for (int d : {2, 3, 4}) {
    EXPECT_EQ(b.force[d], 0.0) << d;
    EXPECT_EQ(b.d_force_d_q.row(d).cwiseAbs().maxCoeff(), 0.0) << d;
    EXPECT_EQ(b.d_force_d_qdot.row(d).cwiseAbs().maxCoeff(), 0.0) << d;
  }
  for (int d : {0, 1, 5}) EXPECT_EQ(b.force[d], a.force[d]) << d;
  EXPECT_EQ(b.dissipated_power, a.dissipated_power);
}

TEST(BladedDisk, TangentsMatchFiniteDifferencesWithPlowingAndFriction) {
  for (bool plowing : {false, true}) expect_disk_tangents_match(sixteen_blades(plowing), 0.0);
}

// The contact laws beyond the linear one (contact_law.hpp): a power law and Kelvin–Voigt damping
// on the penetration rate, in each element, with friction, and the gap ring's KB too. The states
// are in contact with N well above the floor (the law is smooth there).
TEST(ContactLaws, PowerLawAndContactDampingTangentsMatchFiniteDifferences) {
  for (auto slip : {RadialGapParameters::Slip::Spin, RadialGapParameters::Slip::Surface}) {
    RadialGapParameters p;
    p.clearance = 0.2;
    p.stiffness = 2e6;  // lbf/in^1.5
    p.exponent = 1.5;
    p.contact_damping = 400.0;
    p.friction = PiecewiseLinear(0.1);
    p.slip = slip;
    p.radius = 10.0;
    p.regularization_velocity = 50.0;
    const RadialGap gap("gap", 0, Index{1}, p);
    Vector q(5), v(5);  // rotor ux, uy, rz, case ux, uy: relative (0.20, −0.13), δ ≈ 0.039
    q << 0.21, -0.12, 0.0, 0.01, 0.01;
    v << 3.0, 7.0, 0.8, -0.5, 0.2;
    expect_tangents_match(gap, {0, 0.3, 5.0, 0}, q, v, 0.2, 10.0);
  }
  GapRingParameters r;
  r.count = 7;
  r.opening = 0.05;
  r.closed_stiffness = 1e6;
  r.exponent = 2.0;
  r.contact_damping = 300.0;
  r.open_stiffness = 1e3;
  r.friction = 0.2;
  const GapRing ring("ring", 0, r);
  Vector q(2), v(2);
  q << 0.09, 0.04;
  v << 2.0, -1.0;
  expect_tangents_match(ring, {0, 0, 100.0, 0}, q, v, 0.1, 2.0);
  for (bool plowing : {false, true}) {
    BladedDiskParameters b = sixteen_blades(plowing);
    b.stiffness = 3e6;  // lbf/in^1.5
    b.exponent = 1.5;
    b.contact_damping = 200.0;
    expect_disk_tangents_match(b, 0.4);
  }
}

// The regularised stick–slip law of the radial gap (slip = "surface" with static friction): the
// friction coefficient μ(v) tanh(v/v_reg), μ(v) = μ + (μ_s − μ) exp(−(v/v_s)²).
TEST(StickSlip, TheFrictionPeaksAtTheStaticValueAndFallsToTheSlidingOne) {
  RadialGapParameters p;
  p.clearance = 0.1;
  p.stiffness = 5e5;
  p.friction = PiecewiseLinear(0.1);
  p.static_friction = 0.3;
  p.stribeck_velocity = 2.0;
  p.slip = RadialGapParameters::Slip::Surface;
  p.radius = 10.0;
  p.regularization_velocity = 0.01;  // v_reg ≪ v_s: the law reaches μ_s within 1e-4
  const RadialGap gap("gap", 0, std::nullopt, p);
  // δ = 0.02 at rest in the x direction; the slip speed is Ω R + e_t·u̇ = Ω R (u̇ = 0).
  Vector q(3), v(3);
  q << 0.12, 0.0, 0.0;
  v << 0.0, 0.0, 0.0;
  const double n = 5e5 * 0.02;
  const auto coefficient = [&](double slip) {  // |F_t| / N at a slip speed
    ForceContribution c;
    gap.evaluate({0, 0, slip / 10.0, 0}, q, v, c);
    return std::abs(c.force[1]) / n;
  };
  double peak = 0;
  for (int i = 1; i <= 400; ++i) peak = std::max(peak, coefficient(0.001 * i));
  EXPECT_NEAR(peak, 0.3, 3e-4);  // breakaway at μ_s (tanh and the Stribeck fall overlap there)
  EXPECT_NEAR(coefficient(20.0), 0.1, 1e-12);  // ten v_s on: the sliding μ (e^−100)
  // By hand at v = v_s: μ(v_s) = 0.1 + 0.2/e, tanh(200) = 1.
  EXPECT_NEAR(coefficient(2.0), 0.1 + 0.2 * std::exp(-1.0), 1e-12);
  // Tangents where the fall is steepest (v = v_s/√2), with whirl, twist rate and a case node.
  RadialGapParameters pc = p;
  pc.regularization_velocity = 0.5;
  const RadialGap coupled("gap", 0, Index{1}, pc);
  Vector qc(5), vc(5);
  qc << 0.09, 0.08, 0.0, 0.01, -0.02;
  vc << 0.3, -0.2, 0.01, 0.1, 0.05;
  expect_tangents_match(coupled, {0, 0, 0.14, 0}, qc, vc, 0.1, 1.0);
  // Refused: static friction below the sliding one, or without the surface slip.
  RadialGapParameters bad = p;
  bad.static_friction = 0.05;
  EXPECT_THROW(RadialGap("gap", 0, std::nullopt, bad), ModelError);
  bad = p;
  bad.slip = RadialGapParameters::Slip::Spin;
  EXPECT_THROW(RadialGap("gap", 0, std::nullopt, bad), ModelError);
}

// An out-of-round casing (casing_profile.hpp): the clearance g + Δ(θ), Δ linear in θ between
// measured points. The force is −N ν, ν = ∂δ/∂u = e_r − (Δ′/r) e_t: the casing's normal.
TEST(CasingProfile, AnOutOfRoundRadialGapPushesAlongTheCasingsNormal) {
  using std::numbers::pi;
  const CasingProfile profile({0.0, pi / 2, pi, 3 * pi / 2}, {0.0, 0.02, -0.01, 0.01});
  EXPECT_NEAR(profile.at(pi / 4).change, 0.01, 1e-15);
  EXPECT_NEAR(profile.at(pi / 4).slope, 0.02 / (pi / 2), 1e-15);
  EXPECT_NEAR(profile.at(-pi / 4).change, 0.005, 1e-15);  // the closing segment, 270° to 360°
  EXPECT_NEAR(profile.at(2 * pi + pi / 4).change, 0.01, 1e-15);
  RadialGapParameters p;
  p.clearance = 0.1;
  p.stiffness = 5e5;
  p.profile = profile;
  const RadialGap gap("gap", 0, std::nullopt, p);
  // At θ = 30°: clearance 0.1 + 0.02·(30/90), the rotor at r = 0.12.
  const double theta = pi / 6, r = 0.12, clearance = 0.1 + 0.02 / 3;
  Vector q(2), v(2);
  q << r * std::cos(theta), r * std::sin(theta);
  v << 0.0, 0.0;
  ForceContribution c;
  gap.evaluate({}, q, v, c);
  const Eigen::Vector2d er(std::cos(theta), std::sin(theta)), et(-er.y(), er.x());
  const Eigen::Vector2d nu = er - (0.02 / (pi / 2)) / r * et;
  EXPECT_NEAR((c.force.head<2>() + 5e5 * (r - clearance) * nu).norm(), 0.0, 1e-9);
  // The force is normal to the casing curve ρ(θ) = g + Δ(θ) (tangent ρ′ e_r + ρ e_t) where the
  // rotor meets it: at r = ρ, ν · (ρ′ e_r + ρ e_t) = ρ′ − ρ′ ρ/r = 0.
  q << clearance * std::cos(theta) * 1.0001, clearance * std::sin(theta) * 1.0001;
  gap.evaluate({}, q, v, c);
  const Eigen::Vector2d tangent = (0.02 / (pi / 2)) * er + clearance * et;
  EXPECT_NEAR(c.force.head<2>().normalized().dot(tangent.normalized()), 0.0, 1e-4);
  // Tangents with friction, damping and a case node, inside a segment.
  RadialGapParameters pc = p;
  pc.friction = PiecewiseLinear(0.1);
  pc.contact_damping = 300.0;
  const RadialGap coupled("gap", 0, Index{1}, pc);
  Vector qc(4), vc(4);
  qc << 0.12, 0.07, 0.01, -0.01;
  vc << 1.0, -2.0, 0.5, 0.3;
  expect_tangents_match(coupled, {0, 0, 300.0, 0}, qc, vc, 0.1, 1.0);
  // A profile of zeros is the round casing, to the bit.
  RadialGapParameters zero = pc, round = pc;
  zero.profile = CasingProfile({0.0, pi}, {0.0, 0.0});
  round.profile = CasingProfile();
  ForceContribution a, b;
  RadialGap("gap", 0, Index{1}, zero).evaluate({0, 0, 300.0, 0}, qc, vc, a);
  RadialGap("gap", 0, Index{1}, round).evaluate({0, 0, 300.0, 0}, qc, vc, b);
  EXPECT_EQ(a.force, b.force);
  EXPECT_EQ(a.d_force_d_q, b.d_force_d_q);
  // The outline follows the profile; a profile that closes the clearance is refused.
  const auto outline = gap.clearance_outline();
  EXPECT_NEAR(outline[90].norm(), 0.12, 1e-12);  // at 90°: 0.1 + 0.02
  EXPECT_NEAR(outline[180].norm(), 0.09, 1e-12);
  RadialGapParameters closed = p;
  closed.profile = CasingProfile({0.0, pi}, {0.0, -0.2});
  EXPECT_THROW(RadialGap("gap", 0, std::nullopt, closed), ModelError);
  EXPECT_THROW(CasingProfile({0.0, 7.0}, {0.0, 0.0}), ModelError);  // more than a turn
}

TEST(CasingProfile, ABladedDiskInAnOutOfRoundCasingHasMatchingTangentsAndARoundLimit) {
  using std::numbers::pi;
  for (bool plowing : {false, true}) {
    BladedDiskParameters b = sixteen_blades(plowing);
    b.casing_offset = Eigen::Vector2d::Zero();
    b.contact_damping = 100.0;
    b.profile = CasingProfile({0.1, 1.7, 3.3, 4.9}, {0.02, -0.03, 0.01, 0.0});
    expect_disk_tangents_match(b, 0.4);
    const BladedDisk disk("disk", 0, b);
    Vector q(6), v(6);
    q << 0.21, 0.17, 0.001, 0.002, -0.001, 0.0;
    v << 2.0, -3.0, 0.1, 0.5, -0.7, 0.4;
    // The outputs' penetrations use the same profile.
    ForceContribution c;
    disk.evaluate({0, 0.37, 900.0, 0}, q, v, c);
    double deepest = 0;
    for (const auto& blade : disk.blade_contacts({0, 0.37, 900.0, 0}, q, v))
      deepest = std::max(deepest, blade.penetration);
    EXPECT_NEAR(deepest, c.max_penetration, 1e-15);
    // A profile of zeros is the round casing, to the bit.
    BladedDiskParameters zero = b, round = b;
    zero.profile = CasingProfile({0.0, pi}, {0.0, 0.0});
    round.profile = CasingProfile();
    ForceContribution a, r;
    BladedDisk("disk", 0, zero).evaluate({0, 0.37, 900.0, 0}, q, v, a);
    BladedDisk("disk", 0, round).evaluate({0, 0.37, 900.0, 0}, q, v, r);
    EXPECT_EQ(a.force, r.force);
    EXPECT_EQ(a.d_force_d_q, r.d_force_d_q);
  }
}

TEST(CasingProfile, AGapRingsElementsOpenAtTheProfilesClearance) {
  using std::numbers::pi;
  GapRingParameters p;
  p.count = 4;
  p.opening = 0.1;
  p.closed_stiffness = 1e5;
  p.profile = CasingProfile({0.0, pi / 2, pi, 3 * pi / 2}, {0.02, 0.0, -0.01, 0.0});
  const GapRing ring("ring", 0, p);
  // Element 0 (along +x) opens at 0.12, element 2 (along −x) at 0.09.
  Vector q(2), v = Vector::Zero(2);
  q << 0.125, 0.0;
  ForceContribution c;
  ring.evaluate({}, q, v, c);
  EXPECT_NEAR(c.force[0], -1e5 * 0.005, 1e-9);
  q << -0.095, 0.0;
  ring.evaluate({}, q, v, c);
  EXPECT_NEAR(c.force[0], 1e5 * 0.005, 1e-9);
  // The outline's corner between elements 0 and 1 is where x = 0.12 and y = 0.1 meet.
  const auto outline = ring.clearance_outline();
  EXPECT_NEAR((outline[0] - Eigen::Vector2d(0.12, 0.1)).norm(), 0.0, 1e-12);
  p.profile = CasingProfile({0.0, 1.0}, {0.0, -0.2});
  EXPECT_THROW(GapRing("ring", 0, p), ModelError);
}

TEST(ContactLaws, ValuesByHandTheFloorAndTheDissipatedPower) {
  ContactLaw hertz{2e6, 1.5, std::nullopt, 0.0};
  ContactLaw::Value v = hertz.at(0.01, 5.0);
  EXPECT_NEAR(v.force, 2e6 * std::pow(0.01, 1.5), 1e-9);
  EXPECT_NEAR(v.d_penetration, 1.5 * 2e6 * std::sqrt(0.01), 1e-9);
  EXPECT_EQ(v.d_rate, 0.0);
  EXPECT_EQ(v.dissipated_power, 0.0);
  const ContactLaw damped{1e5, 1.0, std::nullopt, 50.0};
  v = damped.at(0.02, -10.0);  // 2000 − 500 lbf: still pushing
  EXPECT_DOUBLE_EQ(v.force, 1500.0);
  EXPECT_DOUBLE_EQ(v.elastic, 2000.0);
  EXPECT_DOUBLE_EQ(v.d_rate, 50.0);
  EXPECT_DOUBLE_EQ(v.dissipated_power, 50.0 * 100.0);  // c δ̇², taken from the motion
  v = damped.at(0.02, -50.0);  // 2000 − 2500 lbf: it would pull, so it exerts nothing
  EXPECT_EQ(v.force, 0.0);
  EXPECT_EQ(v.d_penetration, 0.0);
  EXPECT_EQ(v.d_rate, 0.0);
  EXPECT_DOUBLE_EQ(v.dissipated_power, 2000.0 * 50.0);  // −N_e δ̇: never given back
  const ContactLaw table{
      0, 1.0, PiecewiseLinear({0.0, 0.1}, {0.0, 1e3}, PiecewiseLinear::Beyond::ExtendLast), 10.0};
  EXPECT_DOUBLE_EQ(table.at(0.05, 1.0).force, 510.0);
  EXPECT_DOUBLE_EQ(table.at(0.05, 1.0).d_penetration, 1e4);
  // Laws that cannot be used are refused, naming the element.
  EXPECT_THROW((ContactLaw{1e5, 0.5, std::nullopt, 0}.check("radial gap")), ModelError);
  EXPECT_THROW((ContactLaw{1e5, 1.0, std::nullopt, -1}.check("radial gap")), ModelError);
  EXPECT_THROW((ContactLaw{0, 1.0, std::nullopt, 0}.check("radial gap")), ModelError);
  EXPECT_THROW((ContactLaw{0, 2.0, table.table, 0}.check("radial gap")), ModelError);
  std::string message;
  try {
    ContactLaw{1e5, 0.5, std::nullopt, 0}.check("gap ring");
  } catch (const ModelError& e) {
    message = e.what();
  }
  EXPECT_NE(message.find("gap ring: the force exponent must be >= 1"), std::string::npos)
      << message;
}

// Squeeze-film damper (theory.md §6.8): on a circular centred orbit of radius e = ε c at whirl
// speed ω, the short-bearing film gives in closed form (Vance, Rotordynamics of Turbomachinery,
// §5) a radial force F_r and a tangential force F_t (against the whirl), with s = μ R L³ ω / c²:
//   π film:  F_r = −s 2ε²/(1−ε²)²,  F_t = −s π ε / (2 (1−ε²)^(3/2));
//   2π film: F_r = 0,               F_t = −s π ε / (1−ε²)^(3/2).
// Checked at four angles of the orbit to 1e-11 (the quadrature reaches rounding up to ε = 0.95).
TEST(SqueezeFilmDamper, ACircularCentredOrbitGivesTheShortBearingForces) {
  SqueezeFilmDamperParameters p;
  p.radius = 2.5;        // in
  p.length = 0.8;        // in
  p.clearance = 0.01;    // in
  p.viscosity = 2.5e-6;  // reyn (lbf·s/in²)
  const double w = 800.0;
  for (auto film :
       {SqueezeFilmDamperParameters::Film::Cavitated, SqueezeFilmDamperParameters::Film::Full}) {
    p.film = film;
    const SqueezeFilmDamper sfd("sfd", 0, p);
    for (double eps : {0.1, 0.5, 0.8, 0.95}) {
      const double s =
          p.viscosity * p.radius * std::pow(p.length, 3) * w / (p.clearance * p.clearance);
      const double root = 1 - eps * eps;
      const bool pi = film == SqueezeFilmDamperParameters::Film::Cavitated;
      const double fr = pi ? -s * 2 * eps * eps / (root * root) : 0.0;
      const double ft = -s * (pi ? 0.5 : 1.0) * kPi * eps / std::pow(root, 1.5);
      for (double angle : {0.0, 1.0, 2.5, -2.0}) {
        const Eigen::Vector2d er(std::cos(angle), std::sin(angle)), et(-er.y(), er.x());
        const double e = eps * p.clearance;
        const Vector q = e * er, v = e * w * et;
        ForceContribution c;
        sfd.evaluate({}, q, v, c);
        const Eigen::Vector2d f = c.force.head<2>();
        const double scale = std::hypot(fr, ft);
        EXPECT_NEAR(f.dot(er), fr, 1e-11 * scale) << "eps " << eps << " angle " << angle;
        EXPECT_NEAR(f.dot(et), ft, 1e-11 * scale) << "eps " << eps << " angle " << angle;
        EXPECT_NEAR(c.dissipated_power, -ft * e * w, 1e-11 * scale * e * w);
      }
    }
  }
}

TEST(SqueezeFilmDamper, TangentsMatchFiniteDifferencesAndTheHousingIsAHardLimit) {
  SqueezeFilmDamperParameters p{2.5, 0.8, 0.01, 2.5e-6};
  Vector q(2), v(2);
  q << 0.004, -0.005;  // ε = 0.64, off the squeezed half's centre
  v << 3.0, 1.5;
  for (auto film :
       {SqueezeFilmDamperParameters::Film::Cavitated, SqueezeFilmDamperParameters::Film::Full}) {
    p.film = film;
    const SqueezeFilmDamper sfd("sfd", 0, p);
    expect_tangents_match(sfd, {}, q, v, 0.01, 3.0);
    // On a case node: the relative motion, and the housing takes the opposite force.
    const CasingCoupled coupled(std::make_shared<SqueezeFilmDamper>("sfd", 0, p), 1);
    Vector qc(4), vc(4);
    qc << q[0] + 0.001, q[1], 0.001, 0.0;
    vc << v[0] - 0.5, v[1], -0.5, 0.0;
    expect_tangents_match(coupled, {}, qc, vc, 0.01, 3.0);
  }
  // At rest the π film has no squeezed half: no force, and for Newton's first step the tangent
  // is the mean over the whirl's directions, half the full film's.
  p.film = SqueezeFilmDamperParameters::Film::Cavitated;
  ForceContribution rest, full;
  SqueezeFilmDamper("sfd", 0, p).evaluate({}, q, Vector::Zero(2), rest);
  p.film = SqueezeFilmDamperParameters::Film::Full;
  SqueezeFilmDamper("sfd", 0, p).evaluate({}, q, Vector::Zero(2), full);
  EXPECT_TRUE(rest.force.isZero());
  EXPECT_TRUE(rest.d_force_d_qdot.isApprox(0.5 * full.d_force_d_qdot, 1e-14));
  // The journal at the housing: a recoverable error (a shorter step may stay inside).
  ForceContribution c;
  const SqueezeFilmDamper sfd("sfd", 0, p);
  EXPECT_THROW(sfd.evaluate({}, Eigen::Vector2d(0.0, 0.00999), v, c), RecoverableError);
  EXPECT_THROW(SqueezeFilmDamper("sfd", 0, {2.5, 0.8, 0.0, 2.5e-6}), ModelError);
  EXPECT_THROW(SqueezeFilmDamper("sfd", 0, {2.5, -0.8, 0.01, 2.5e-6}), ModelError);
}

// On a casing node: the rigid-casing force at the relative motion on the rotor, its negative on
// the casing (action and reaction on each DOF), and tangents that match central differences.
TEST(CasingCoupled, ActsOnTheRelativeMotionAndLoadsTheCasingOpposite) {
  GapRingParameters ring;
  ring.count = 8;
  ring.start_angle = 0.1;
  ring.opening = 0.2;
  ring.closed_stiffness = 2e5;
  ring.friction = 0.1;
  BladedDiskParameters disk;
  disk.blades = 16;
  disk.tip_radius = 10.0;
  disk.casing_radius = 10.2;
  disk.stiffness = 5e5;
  disk.friction = PiecewiseLinear(0.1);
  const std::vector<std::shared_ptr<const ForceElement>> rigid = {
      std::make_shared<GapRing>("ring", 0, ring), std::make_shared<BladedDisk>("disk", 0, disk)};
  for (const auto& inner : rigid) {
    const CasingCoupled coupled(inner, 3);
    const Index n = static_cast<Index>(inner->dofs().size());
    ASSERT_EQ(coupled.dofs().size(), 2 * inner->dofs().size());
    for (Index i = 0; i < n; ++i)
      EXPECT_EQ(coupled.dofs()[static_cast<std::size_t>(n + i)],
                3 * kDofsPerNode + inner->dofs()[static_cast<std::size_t>(i)] % kDofsPerNode);
    Vector q = Vector::Zero(2 * n), v = Vector::Zero(2 * n);
    q[0] = 0.31;  // rotor
    q[1] = 0.12;
    q[n] = 0.05;  // casing
    q[n + 1] = -0.02;
    v[0] = 1.0;
    v[n + 1] = 0.5;
    const KinematicState state{0, 0.37, 900.0, 0};
    ForceContribution c, alone;
    coupled.evaluate(state, q, v, c);
    inner->evaluate(state, q.head(n) - q.tail(n), v.head(n) - v.tail(n), alone);
    ASSERT_TRUE(c.active) << inner->kind();
    EXPECT_EQ((c.force.head(n) - alone.force).norm(), 0.0);
    EXPECT_EQ((c.force.head(n) + c.force.tail(n)).norm(), 0.0) << "action and reaction";
    EXPECT_EQ(c.dissipated_power, alone.dissipated_power);
    expect_tangents_match(coupled, state, q, v, 0.2, 1.0);
  }
  EXPECT_THROW(CasingCoupled(rigid.front(), 0), ModelError);  // the casing is the rotor node
}

}  // namespace
}  // namespace rubdyn
