// A flexible casing ring's contact (theory.md §6.6): the chord weights and their derivatives,
// the statics of the shared force, the radial gap against a deformed ring (the least-gap angle
// against a dense search, the rigid-ring limit equal to the case-node gap, a normal force that
// is the gradient of its potential, tangents against central differences) and bad rings.
#include <gtest/gtest.h>

#include <cmath>
#include <numbers>

#include "rubdyn/core/error.hpp"
#include "rubdyn/interaction/bladed_disk.hpp"
#include "rubdyn/interaction/casing_coupled.hpp"
#include "rubdyn/interaction/casing_ring.hpp"
#include "rubdyn/interaction/gap_ring.hpp"
#include "rubdyn/interaction/radial_gap.hpp"
#include "rubdyn/interaction/ring_radial_gap.hpp"
#include "support/tangent_check.hpp"
#include "support/test_models.hpp"

namespace rubdyn {
namespace {

constexpr double kPi = std::numbers::pi;
using Vec2 = Eigen::Vector2d;
using test::expect_tangents_match;

// A ring of `count` nodes of radius R about the axis, turned by `phase`, as node positions
// 1..count (0 is the rotor node); listed out of order on purpose (the ring sorts them).
CasingRing round_ring(int count, double radius, double phase = 0.1) {
  std::vector<Index> nodes;
  std::vector<Vec2> positions;
  for (int k = count - 1; k >= 0; --k) {
    const double a = phase + 2 * kPi * k / count;
    nodes.push_back(k + 1);
    positions.emplace_back(radius * std::cos(a), radius * std::sin(a));
  }
  return CasingRing(nodes, positions);
}

double cross(const Vec2& a, const Vec2& b) { return a.x() * b.y() - a.y() * b.x(); }

TEST(CasingRing, AContactMeetsTheChordOnItsRayWithWeightsWhoseDerivativesMatch) {
  const CasingRing ring = round_ring(7, 2.0);
  for (double theta = -7.0; theta < 7.0; theta += 0.173) {
    const CasingRing::Share sh = ring.at(theta);
    ASSERT_GE(sh.s, -1e-12);
    ASSERT_LE(sh.s, 1 + 1e-12);
    EXPECT_EQ(sh.b, (sh.a + 1) % ring.size());
    const Vec2 p = ring.point(theta);
    // On the ray at θ (not the opposite one) and on the chord.
    EXPECT_NEAR(cross(p, Vec2(std::cos(theta), std::sin(theta))), 0.0, 1e-13);
    EXPECT_GT(p.dot(Vec2(std::cos(theta), std::sin(theta))), 0.0);
    // Central differences on the same chord: O(h²) ≈ 1e-10 at h = 1e-5; to 1e-7.
    const double h = 1e-5;
    const auto plus = ring.on_chord(sh.a, theta + h), minus = ring.on_chord(sh.a, theta - h);
    EXPECT_NEAR(sh.ds, (plus.s - minus.s) / (2 * h), 1e-7 * (1 + std::abs(sh.ds)));
    EXPECT_NEAR(sh.dds, (plus.ds - minus.ds) / (2 * h), 1e-6 * (1 + std::abs(sh.dds)));
  }
  // At a node the weight of that node is 1.
  const CasingRing::Share at_node = ring.at(ring.angles()[3]);
  EXPECT_EQ(at_node.a, 3u);
  EXPECT_NEAR(at_node.s, 0.0, 1e-14);
}

TEST(CasingRing, TheSharedForceHasTheContactForcesResultantAndMoment) {
  const CasingRing ring = round_ring(9, 1.5, -0.4);
  const Vec2 force(3.0, -7.0);
  for (double theta : {0.0, 0.5, 2.9, -2.2}) {
    const CasingRing::Share sh = ring.at(theta);
    const Vec2 fa = (1 - sh.s) * force, fb = sh.s * force;
    EXPECT_LT((fa + fb - force).norm(), 1e-14);
    const double moment = cross(ring.positions()[sh.a], fa) + cross(ring.positions()[sh.b], fb);
    EXPECT_NEAR(moment, cross(ring.point(theta), force), 1e-13);
  }
}

TEST(CasingRing, RingsThatDoNotGoAroundTheAxisAreRefusedByName) {
  const auto expect_refused = [](std::vector<Vec2> positions, const char* words) {
    std::vector<Index> nodes;
    std::vector<int> ids;
    for (std::size_t i = 0; i < positions.size(); ++i) {
      nodes.push_back(static_cast<Index>(i) + 4);
      ids.push_back(static_cast<int>(i) + 101);
    }
    try {
      CasingRing(nodes, positions, ids);
      ADD_FAILURE() << "accepted: " << words;
    } catch (const ModelError& e) {
      EXPECT_NE(std::string(e.what()).find(words), std::string::npos) << e.what();
    }
  };
  expect_refused({{1, 0}, {0, 1}}, "at least 3 nodes");
  expect_refused({{1, 0}, {0, 1}, {-1, 0}, {0, 0}}, "node 104 lies on the rotor axis");
  expect_refused({{1, 0}, {0, 1}, {-1, 0}, {2, 0}}, "lie at the same angle");
  expect_refused({{1, 0}, {0, 1}, {-1, 0.1}}, "degrees apart about the axis");
}

// The radial gap's parameters for the checks: g = 1 mm, k = 1e7 N/m.
RadialGapParameters gap_parameters() {
  RadialGapParameters p;
  p.clearance = 1e-3;
  p.stiffness = 1e7;
  return p;
}

// The local state of a ring gap: the rotor's ux, uy (and rz), then each ring node's ux, uy in
// the ring's order. The ring is deformed smoothly (an ovalised n = 2 shape plus a shift).
Vector deformed_state(const RingRadialGap& e, const Vec2& rotor, double oval, double twist = 0) {
  const CasingRing& ring = e.ring();
  const bool torque = e.parameters().radius > 0;
  Vector q = Vector::Zero(static_cast<Index>(e.dofs().size()));
  q[0] = rotor.x();
  q[1] = rotor.y();
  if (torque) q[2] = twist;
  const Index base = torque ? 3 : 2;
  for (std::size_t i = 0; i < ring.size(); ++i) {
    const double a = ring.angles()[i];
    const Vec2 er(std::cos(a), std::sin(a)), et(-er.y(), er.x());
    const Vec2 u = oval * (std::cos(2 * a) * er - 0.5 * std::sin(2 * a) * et) + Vec2(2e-5, -1e-5);
    q[base + 2 * static_cast<Index>(i)] = u.x();
    q[base + 2 * static_cast<Index>(i) + 1] = u.y();
  }
  return q;
}

TEST(RingRadialGap, TheContactIsWhereTheGapIsLeastOnTheDeformedRing) {
  const RingRadialGap e("gap", 0, round_ring(16, 0.5), gap_parameters());
  for (double angle : {0.3, 1.9, -2.5}) {
    const Vector q = deformed_state(e, 1.2e-3 * Vec2(std::cos(angle), std::sin(angle)), 2e-4);
    const RingRadialGap::Contact c = e.contact(q);
    // A dense search of h(θ) = g + e_r·(u_c(θ) − u) over 200 000 angles.
    double best = -1e9, best_angle = 0;
    for (int k = 0; k < 200000; ++k) {
      const double t = 2 * kPi * k / 200000;
      const CasingRing::Share sh = e.ring().at(t);
      const Vec2 ua(q[2 + 2 * static_cast<Index>(sh.a)], q[3 + 2 * static_cast<Index>(sh.a)]);
      const Vec2 ub(q[2 + 2 * static_cast<Index>(sh.b)], q[3 + 2 * static_cast<Index>(sh.b)]);
      const double phi =
          Vec2(std::cos(t), std::sin(t)).dot(Vec2(q[0], q[1]) - ua - sh.s * (ub - ua));
      if (phi > best) {
        best = phi;
        best_angle = t;
      }
    }
    // The sampled maximum is within (π/1e5)² |u| of the true one: 1e-12 m here.
    EXPECT_NEAR(c.penetration, best - 1e-3, 1e-12);
    EXPECT_GE(c.penetration, best - 1e-3 - 1e-15);
    EXPECT_NEAR(std::remainder(c.angle - best_angle, 2 * kPi), 0.0, 1e-4);
  }
}

TEST(RingRadialGap, ARingMovingRigidlyIsTheCaseNodesGap) {
  RadialGapParameters p = gap_parameters();
  p.friction = PiecewiseLinear(0.15);
  p.radius = 0.3;
  p.exponent = 1.5;
  p.stiffness = 3e8;
  p.contact_damping = 400;
  const RingRadialGap ring("gap", 0, round_ring(12, 0.5), p);
  const RadialGap rigid("gap", 0, Index{1}, p);  // rotor ux uy rz, case ux uy
  const Vec2 u(0.8e-3, 0.9e-3), uc(-1e-4, 2e-4), ud(0.3, -0.2), ucd(0.05, 0.01);
  Vector q = Vector::Zero(static_cast<Index>(ring.dofs().size())), v = q;
  q.head<3>() << u, 0.01;
  v.head<3>() << ud, 2.0;
  for (std::size_t i = 0; i < 12; ++i) {
    q.segment<2>(3 + 2 * static_cast<Index>(i)) = uc;
    v.segment<2>(3 + 2 * static_cast<Index>(i)) = ucd;
  }
  Vector qr(5), vr(5);
  qr << u, 0.01, uc;
  vr << ud, 2.0, ucd;
  const KinematicState spin{0, 0.7, 500, 0};
  ForceContribution a, b;
  ring.evaluate(spin, q, v, a);
  rigid.evaluate(spin, qr, vr, b);
  ASSERT_TRUE(a.active && b.active);
  // The rotor's force and torque, the reaction summed over the ring, and the tangents summed
  // over the ring's nodes: the same numbers but for rounding (1e-9 of the force).
  const double tol = 1e-9 * b.force.cwiseAbs().maxCoeff();
  for (int i = 0; i < 3; ++i) EXPECT_NEAR(a.force[i], b.force[i], tol) << i;
  Vec2 reaction = Vec2::Zero();
  for (std::size_t i = 0; i < 12; ++i)
    reaction += a.force.segment<2>(3 + 2 * static_cast<Index>(i));
  EXPECT_NEAR(reaction.x(), b.force[3], tol);
  EXPECT_NEAR(reaction.y(), b.force[4], tol);
  const auto summed = [](const Matrix& m) {  // ring columns and rows summed into one node
    Matrix s = Matrix::Zero(5, 5);
    for (Index i = 0; i < m.rows(); ++i)
      for (Index j = 0; j < m.cols(); ++j)
        s(i < 3 ? i : 3 + (i - 3) % 2, j < 3 ? j : 3 + (j - 3) % 2) += m(i, j);
    return s;
  };
  EXPECT_LT((summed(a.d_force_d_q) - b.d_force_d_q).norm(), 1e-8 * b.d_force_d_q.norm());
  EXPECT_LT((summed(a.d_force_d_qdot) - b.d_force_d_qdot).norm(), 1e-8 * b.d_force_d_qdot.norm());
  EXPECT_NEAR(a.dissipated_power, b.dissipated_power, 1e-9 * std::abs(b.dissipated_power));
  // It touches the rotor and two ring nodes only.
  EXPECT_EQ(a.touched.size(), 7u);
}

TEST(RingRadialGap, TheNormalForceIsTheGradientOfTheContactsPotential) {
  // Linear law without friction or damping: F = −∇V with V = k δ²/2, by central differences of
  // V (h = 1e-8 of a 1e-3 state: O(h²) error 1e-10 relative; to 1e-6 of the force).
  const RingRadialGap e("gap", 0, round_ring(16, 0.5), gap_parameters());
  const Vector q = deformed_state(e, Vec2(1.1e-3, 0.5e-3), 1.5e-4);
  const Vector v = Vector::Zero(q.size());
  ForceContribution c;
  e.evaluate({}, q, v, c);
  ASSERT_TRUE(c.active);
  const auto potential = [&](const Vector& x) {
    const double d = e.contact(x).penetration;
    return d > 0 ? 0.5 * 1e7 * d * d : 0.0;
  };
  const double h = 1e-8;
  for (Index j = 0; j < q.size(); ++j) {
    Vector qp = q, qm = q;
    qp[j] += h;
    qm[j] -= h;
    EXPECT_NEAR(c.force[j], -(potential(qp) - potential(qm)) / (2 * h),
                1e-6 * c.force.cwiseAbs().maxCoeff())
        << j;
  }
  // The shares point along e_r(θ*) and have the moment of the reaction at the chord point,
  // which lies on the ray at θ*: none about the axis.
  double moment = 0;
  const CasingRing& ring = e.ring();
  for (std::size_t i = 0; i < ring.size(); ++i)
    moment += cross(ring.positions()[i], c.force.segment<2>(2 + 2 * static_cast<Index>(i)));
  EXPECT_NEAR(moment, 0.0, 1e-12 * c.force.cwiseAbs().maxCoeff());
}

TEST(RingRadialGap, TangentsMatchFiniteDifferences) {
  RadialGapParameters p = gap_parameters();
  p.exponent = 1.5;
  p.stiffness = 3e8;
  p.contact_damping = 300;
  p.friction = PiecewiseLinear(0.2);
  p.radius = 0.25;
  for (auto slip : {RadialGapParameters::Slip::Spin, RadialGapParameters::Slip::Surface}) {
    p.slip = slip;
    p.regularization_velocity = 0.5;
    const RingRadialGap e("gap", 0, round_ring(16, 0.5), p);
    const Vector q = deformed_state(e, Vec2(-0.9e-3, 0.7e-3), 1e-4, 0.02);
    ASSERT_FALSE(e.contact(q).at_node);
    Vector v = Vector::LinSpaced(q.size(), -0.3, 0.4);
    v[2] = -30.0;  // a twist rate that makes the surface slip small: tanh's slope matters
    expect_tangents_match(e, {0, 0.3, 100.0, 0}, q, v, 1e-3, 1.0);
  }
  // A casing profile taken at the ring's nodes and an offset casing centre.
  p.profile = CasingProfile({0.0, 2.0, 4.0}, {0.0, 2e-4, -1e-4});
  p.casing_offset = Vec2(1e-4, -5e-5);
  const RingRadialGap e("gap", 0, round_ring(16, 0.5), p);
  const Vector q = deformed_state(e, Vec2(0.2e-3, -1.1e-3), 1e-4, 0.0);
  expect_tangents_match(e, {0, 0.3, 100.0, 0}, q, Vector::LinSpaced(q.size(), 0.2, -0.1), 1e-3,
                        1.0);
  // A node pushed in by 0.3 mm is a kink of the gap where the rotor meets it: the contact stays
  // at that node for small changes of the state.
  const RingRadialGap kink("gap", 0, round_ring(16, 0.5), gap_parameters());
  Vector qk = deformed_state(kink, Vec2::Zero(), 0.0);
  const double a = kink.ring().angles()[5];
  qk.segment<2>(2 + 2 * 5) -= 3e-4 * Vec2(std::cos(a), std::sin(a));
  qk.head<2>() = 0.9e-3 * Vec2(std::cos(a + 0.01), std::sin(a + 0.01));
  const RingRadialGap::Contact c = kink.contact(qk);
  EXPECT_TRUE(c.at_node);
  EXPECT_NEAR(std::remainder(c.angle - a, 2 * kPi), 0.0, 1e-14);
  expect_tangents_match(kink, {}, qk, Vector::LinSpaced(qk.size(), 0.2, -0.1), 1e-5, 1.0);
}

// The support's 16-blade disk in contact with the Hertz law, with plowing or friction, in a
// casing ring of 24 nodes of radius 12; its state with several blades in contact.
BladedDiskParameters ring_disk(bool plowing) { return test::hertz_bladed_disk(plowing); }

// Disk DOFs (6), then ux, uy, uz of each ring node: the ring shifted by `shift`, plus an
// ovalised shape of amplitude `oval` and an axial wave.
void set_disk_state(const BladedDisk& disk, double oval, const Vec2& shift, Vector& q, Vector& v) {
  const std::size_t count = disk.ring()->size();
  q = Vector::Zero(6 + 3 * static_cast<Index>(count));
  v = q;
  q.head<6>() << 0.21, 0.17, 0.001, 0.002, -0.001, 0.0;
  v.head<6>() << 2.0, -3.0, 0.1, 0.5, -0.7, 0.4;
  for (std::size_t i = 0; i < count; ++i) {
    const double a = disk.ring()->angles()[i];
    const Vec2 er(std::cos(a), std::sin(a));
    const Index at = 6 + 3 * static_cast<Index>(i);
    q.segment<2>(at) = shift + oval * std::cos(2 * a) * er;
    q[at + 2] = 1e-3 * std::sin(a);
    v.segment<2>(at) = Vec2(0.3 * std::sin(3 * a), -0.2);
    v[at + 2] = 0.1;
  }
}

TEST(RingBladedDisk, ARingMovingRigidlyIsTheCaseNodesDisk) {
  for (bool plowing : {false, true}) {
    const BladedDiskParameters p = ring_disk(plowing);
    const BladedDisk ring("disk", 0, p, round_ring(24, 12.0));
    const CasingCoupled rigid(std::make_shared<BladedDisk>("disk", 0, p), 1);
    Vector q, v;
    set_disk_state(ring, 0.0, Vec2(-0.01, 0.02), q, v);
    for (Index i = 0; i < 24; ++i) {  // one motion of the whole ring
      q[6 + 3 * i + 2] = 0.0;
      v.segment<3>(6 + 3 * i) << 0.3, -0.2, 0.1;
    }
    Vector qr(12), vr(12);
    qr << q.head<6>(), -0.01, 0.02, 0, 0, 0, 0;
    vr << v.head<6>(), v.segment<3>(6), 0, 0, 0;
    const KinematicState spin{0, 0.37, 900.0, 0};
    ForceContribution a, b;
    ring.evaluate(spin, q, v, a);
    rigid.evaluate(spin, qr, vr, b);
    ASSERT_TRUE(a.active);
    ASSERT_GE(a.contacts, 2);
    EXPECT_EQ(a.contacts, b.contacts);
    const double tol = 1e-9 * b.force.cwiseAbs().maxCoeff();
    for (int i = 0; i < 6; ++i) EXPECT_NEAR(a.force[i], b.force[i], tol) << i;
    // The ring's nodes together take the case node's reaction on ux, uy, uz.
    Eigen::Vector3d reaction = Eigen::Vector3d::Zero();
    for (Index i = 0; i < 24; ++i) reaction += a.force.segment<3>(6 + 3 * i);
    for (int c = 0; c < 3; ++c) EXPECT_NEAR(reaction[c], b.force[6 + c], tol) << c;
    EXPECT_NEAR(a.dissipated_power, b.dissipated_power, 1e-9 * std::abs(b.dissipated_power));
  }
}

TEST(RingBladedDisk, TangentsMatchFiniteDifferencesOnADeformedRing) {
  for (bool plowing : {false, true}) {
    const BladedDisk disk("disk", 0, ring_disk(plowing), round_ring(24, 12.0));
    Vector q, v;
    set_disk_state(disk, 0.02, Vec2(0.01, -0.005), q, v);
    ForceContribution c;
    disk.evaluate({0, 0.37, 900.0, 0}, q, v, c);
    ASSERT_GE(c.contacts, 2);
    expect_tangents_match(disk, {0, 0.37, 900.0, 0}, q, v, 0.2, 1.0);
    // Only the disk and the ring nodes under touching tips are loaded, and they are listed.
    for (Index i = 0; i < q.size(); ++i) {
      if (c.force[i] != 0 || c.d_force_d_q.row(i).norm() != 0 ||
          c.d_force_d_qdot.row(i).norm() != 0) {
        EXPECT_NE(std::find(c.touched.begin(), c.touched.end(), i), c.touched.end()) << i;
      }
    }
  }
}

// Twelve gap elements (U0 = 0.1 mm, KA = 2e6 with the Hertz exponent, KB = 1e3, damping,
// friction 0.15) in a ring of 10 nodes whose angles do not match the elements'.
GapRingParameters ring_gaps() {
  GapRingParameters p;
  p.count = 12;
  p.start_angle = 0.05;
  p.opening = 1e-4;
  p.closed_stiffness = 3e8;
  p.exponent = 1.5;
  p.contact_damping = 200;
  p.open_stiffness = 1e3;
  p.friction = 0.15;
  return p;
}

TEST(RingGapRing, ARingMovingRigidlyIsTheCaseNodesGapRing) {
  const GapRingParameters p = ring_gaps();
  const GapRing ring("gaps", 0, p, round_ring(10, 0.5));
  const CasingCoupled rigid(std::make_shared<GapRing>("gaps", 0, p), 1);
  const Vec2 u(0.5e-3, -0.3e-3), uc(1e-4, 0.5e-4), ud(0.2, 0.1), ucd(-0.05, 0.02);
  Vector q = Vector::Zero(22), v = q;
  q.head<2>() = u;
  v.head<2>() = ud;
  for (Index i = 0; i < 10; ++i) {
    q.segment<2>(2 + 2 * i) = uc;
    v.segment<2>(2 + 2 * i) = ucd;
  }
  Vector qr(4), vr(4);
  qr << u, uc;
  vr << ud, ucd;
  ForceContribution a, b;
  ring.evaluate({0, 0, 300, 0}, q, v, a);
  rigid.evaluate({0, 0, 300, 0}, qr, vr, b);
  ASSERT_GE(a.contacts, 2);
  const double tol = 1e-12 * b.force.cwiseAbs().maxCoeff();
  for (int i = 0; i < 2; ++i) EXPECT_NEAR(a.force[i], b.force[i], tol);
  Vec2 reaction = Vec2::Zero();
  for (Index i = 0; i < 10; ++i) reaction += a.force.segment<2>(2 + 2 * i);
  EXPECT_NEAR(reaction.x(), b.force[2], tol);
  EXPECT_NEAR(reaction.y(), b.force[3], tol);
  EXPECT_NEAR(a.dissipated_power, b.dissipated_power, 1e-12 * std::abs(b.dissipated_power));
}

TEST(RingGapRing, TangentsMatchFiniteDifferencesOnADeformedRing) {
  const GapRing ring("gaps", 0, ring_gaps(), round_ring(10, 0.5));
  Vector q = Vector::Zero(22), v = Vector::LinSpaced(22, -0.2, 0.3);
  q.head<2>() << 0.45e-3, 0.3e-3;
  for (Index i = 0; i < 10; ++i) {
    const double a = 0.3 * static_cast<double>(i);
    q.segment<2>(2 + 2 * i) = 5e-5 * Vec2(std::cos(2 * a), std::sin(3 * a));
  }
  ForceContribution c;
  ring.evaluate({0, 0, 300, 0}, q, v, c);
  ASSERT_GE(c.contacts, 1);
  expect_tangents_match(ring, {0, 0, 300, 0}, q, v, 1e-4, 1.0);
}

}  // namespace
}  // namespace rubdyn
