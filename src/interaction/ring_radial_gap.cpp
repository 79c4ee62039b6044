#include "rubdyn/interaction/ring_radial_gap.hpp"

#include <fmt/format.h>
#include <algorithm>
#include <array>
#include <cmath>
#include <numbers>

#include "rubdyn/core/error.hpp"

namespace rubdyn {
namespace {

using Vec2 = Eigen::Vector2d;
using Vec6 = Eigen::Matrix<double, 6, 1>;
using Mat6 = Eigen::Matrix<double, 6, 6>;

std::vector<Index> ring_gap_dofs(Index rotor, const CasingRing& ring, bool torque) {
  std::vector<Index> d = {global_dof(rotor, Dof::Ux), global_dof(rotor, Dof::Uy)};
  if (torque) d.push_back(global_dof(rotor, Dof::Rz));
  for (Index node : ring.nodes()) {
    if (node == rotor)
      throw ModelError(fmt::format("the casing ring holds the rotor node (position {})", node));
    d.push_back(global_dof(node, Dof::Ux));
    d.push_back(global_dof(node, Dof::Uy));
  }
  return d;
}

// h's parts at θ on one chord: φ = −h + g = e_r·(D − u_c) − Δ_c and its θ-derivatives, with the
// chord's ring motions (u_a, u_b) and profile changes (Δ_a, Δ_b).
struct Slope {
  double phi = 0, d1 = 0, d2 = 0;
};
Slope slope_at(double theta, const CasingRing::Share& sh, const Vec2& d, const Vec2& ua,
               const Vec2& ub, double da, double db) {
  const Vec2 e(std::cos(theta), std::sin(theta)), et(-e.y(), e.x());
  const Vec2 m = ub - ua;
  const double dd = db - da;
  const Vec2 rel = d - ua - sh.s * m;
  const double em = e.dot(m);
  return {e.dot(rel) - (da + sh.s * dd), et.dot(rel) - sh.ds * (em + dd),
          -e.dot(rel) - 2 * sh.ds * et.dot(m) - sh.dds * (em + dd)};
}

}  // namespace

RingRadialGap::RingRadialGap(std::string name, Index rotor_node, CasingRing ring,
                             RadialGapParameters parameters)
    : ForceElement(std::move(name), ring_gap_dofs(rotor_node, ring, parameters.radius > 0)),
      p_(std::move(parameters)),
      law_{p_.stiffness, p_.exponent, p_.force_table, p_.contact_damping},
      ring_(std::move(ring)),
      has_torque_(p_.radius > 0),
      ring_base_(p_.radius > 0 ? 3 : 2) {
  check_radial_gap(p_, "radial gap");
  if (p_.wear.law != RubStripParameters::Law::None)
    throw ModelError(
        "radial gap: a rub strip wears on a rigid casing (or a case node) only, not on a casing "
        "ring");
  for (double a : ring_.angles())
    node_change_.push_back(p_.profile.round() ? 0.0 : p_.profile.at(a).change);
  for (double c : node_change_)
    if (!(p_.clearance + c >= 0))
      throw ModelError("radial gap: the casing profile closes the clearance at a ring node");
}

RingRadialGap::Contact RingRadialGap::contact(const Vector& q) const {
  const std::size_t count = ring_.size();
  const auto node_motion = [&](std::size_t i) {
    const Index at = ring_base_ + 2 * static_cast<Index>(i);
    return Vec2(q[at], q[at + 1]);
  };
  const Vec2 d = Vec2(q[0], q[1]) - p_.casing_offset;
  const auto slope = [&](std::size_t chord, double theta) {
    const CasingRing::Share sh = ring_.on_chord(chord, theta);
    return std::pair{sh, slope_at(theta, sh, d, node_motion(sh.a), node_motion(sh.b),
                                  node_change_[sh.a], node_change_[sh.b])};
  };
  // The start: the rigid answer (the angle of D) or the ring node of least gap, the better.
  Contact c;
  double theta = std::atan2(d.y(), d.x());
  std::size_t chord = ring_.at(theta).a;
  double best = slope(chord, theta).second.phi;
  for (std::size_t i = 0; i < count; ++i) {
    const double a = ring_.angles()[i];
    const double phi = Vec2(std::cos(a), std::sin(a)).dot(d - node_motion(i)) - node_change_[i];
    if (phi > best) {
      best = phi;
      theta = a;
      chord = i;
    }
  }
  // Ascent on φ = g − h: Newton where φ is concave, else a quarter chord uphill; a chord's end
  // is crossed when φ still rises beyond it, and is the maximum (a kink) when it falls on both
  // sides.
  for (int iteration = 0; iteration < 100; ++iteration) {
    const double lo = ring_.angles()[chord], width = ring_.chord_angle(chord);
    // θ on the chord, in [0, width]: rounding may leave it just outside either end.
    const double turn = 2 * std::numbers::pi;
    double local = theta - lo;
    local -= turn * std::floor(local / turn);
    if (local > width) local = turn - local < local - width ? 0.0 : width;
    const Slope s = slope(chord, lo + local).second;
    if (s.d1 == 0) break;
    const double step = s.d2 < 0 ? -s.d1 / s.d2 : std::copysign(0.25 * width, s.d1);
    const double target = local + step;
    if (target > width || target < 0) {
      const bool up = target > width;
      const std::size_t next = up ? (chord + 1) % count : (chord + count - 1) % count;
      const double end = up ? lo + width : lo;
      const double beyond = slope(next, end).second.d1;
      theta = end;
      if (up ? beyond <= 0 : beyond >= 0) {  // φ falls on both sides: the maximum is the node
        c.at_node = true;
        break;
      }
      chord = next;
      continue;
    }
    theta = lo + target;
    if (std::abs(step) < 1e-15) break;
  }
  const auto [share, s] = slope(chord, theta);
  c.angle = theta;
  c.share = share;
  c.penetration = s.phi - p_.clearance;
  return c;
}

void RingRadialGap::do_evaluate(const KinematicState& state, const Vector& q, const Vector& qdot,
                                ForceContribution& out) const {
  // Listed even without contact: the next evaluation then clears these entries, not the whole
  // matrices (2N + 3 squared).
  out.touched = {0, 1};
  if (has_torque_) out.touched.push_back(2);
  // No contact possible: φ ≤ |D| + max |u_i| − min Δ_i (most evaluations).
  const Vec2 d = Vec2(q[0], q[1]) - p_.casing_offset;
  double reach = 0, least_change = 0;
  for (std::size_t i = 0; i < ring_.size(); ++i) {
    const Index at = ring_base_ + 2 * static_cast<Index>(i);
    reach = std::max(reach, Vec2(q[at], q[at + 1]).squaredNorm());
    least_change = std::min(least_change, node_change_[i]);
  }
  if (!(d.norm() + std::sqrt(reach) - least_change > p_.clearance)) return;
  const Contact c = contact(q);
  const double delta = c.penetration;
  if (!(delta > 0)) return;

  // The local DOFs: the rotor's ux, uy and the two ring nodes' ux, uy (six), and rz.
  const CasingRing::Share& sh = c.share;
  const Index at_a = ring_base_ + 2 * static_cast<Index>(sh.a);
  const Index at_b = ring_base_ + 2 * static_cast<Index>(sh.b);
  const std::array<Index, 6> local = {0, 1, at_a, at_a + 1, at_b, at_b + 1};
  Vec6 x, v;
  for (int i = 0; i < 6; ++i) {
    x[i] = q[local[static_cast<std::size_t>(i)]];
    v[i] = qdot[local[static_cast<std::size_t>(i)]];
  }
  const Vec2 e(std::cos(c.angle), std::sin(c.angle)), et(-e.y(), e.x());
  const double s = sh.s, wa = 1 - s;
  // ∇δ (envelope theorem), the tangential direction, and their θ-derivatives.
  Vec6 grad, tang, tang_theta, grad_theta;
  grad << e, -wa * e, -s * e;
  tang << et, -wa * et, -s * et;
  grad_theta << et, -wa * et + sh.ds * e, -s * et - sh.ds * e;
  tang_theta << -e, wa * e + sh.ds * et, s * e - sh.ds * et;
  // θ*'s motion with q: −(∂φ′/∂q)/φ″ inside a chord (∂φ′/∂q = ∂∇δ/∂θ); none at a node.
  Vec6 theta_q = Vec6::Zero();
  if (!c.at_node) {
    const Vec2 ua(x[2], x[3]), ub(x[4], x[5]);
    const double curvature =
        slope_at(c.angle, sh, d, ua, ub, node_change_[sh.a], node_change_[sh.b]).d2;
    if (curvature < 0) theta_q = -grad_theta / curvature;
  }
  const Mat6 hessian = grad_theta * theta_q.transpose();  // ∂²δ/∂q²
  const ContactLaw::Value law = law_.at(delta, grad.dot(v));
  const double n = law.force;
  if (!(n > 0)) {
    out.dissipated_power = law.dissipated_power;
    return;
  }
  const Vec6 dn_dq = law.d_penetration * grad + law.d_rate * (hessian * v);
  const Vec6 dn_dv = law.d_rate * grad;
  Vec6 f = -n * grad;
  Mat6 df_dq = -grad * dn_dq.transpose() - n * hessian;
  Mat6 df_dv = -grad * dn_dv.transpose();
  Vec6 df_dtwist = Vec6::Zero(), dt_dq = Vec6::Zero(), dt_dv = Vec6::Zero();
  double torque = 0, dt_dtwist = 0;
  const double mu = p_.slip == RadialGapParameters::Slip::Spin && !(state.speed > 0)
                        ? 0.0
                        : p_.friction(state.time);
  if (mu != 0) {
    // Slip of the rotor surface over the ring's material point: (Ω + ṙz) R + t·q̇.
    const double twist_rate = has_torque_ ? qdot[2] : 0.0;
    const double v_slip = (state.speed + twist_rate) * p_.radius + tang.dot(v);
    const SlipFactor slip = slip_factor(p_, mu, v_slip);
    const double sg = slip.value;
    const Vec6 dsg_dq = slip.slope * tang_theta.dot(v) * theta_q;
    const Vec6 dsg_dv = slip.slope * tang;
    const double dsg_dtwist = slip.slope * p_.radius;
    f += -mu * n * sg * tang;
    df_dq += -mu * (sg * tang * dn_dq.transpose() + n * tang * dsg_dq.transpose() +
                    n * sg * tang_theta * theta_q.transpose());
    df_dv += -mu * tang * (sg * dn_dv + n * dsg_dv).transpose();
    if (has_torque_) {
      df_dtwist = -mu * n * dsg_dtwist * tang;
      torque = -mu * n * sg * p_.radius;
      dt_dq = -mu * p_.radius * (sg * dn_dq + n * dsg_dq);
      dt_dv = -mu * p_.radius * (sg * dn_dv + n * dsg_dv);
      dt_dtwist = -mu * p_.radius * n * dsg_dtwist;
    }
    out.dissipated_power = mu * n * sg * v_slip;
  }
  out.dissipated_power += law.dissipated_power;
  out.active = true;
  out.contacts = 1;
  out.max_penetration = delta;
  for (int i = 0; i < 6; ++i) {
    const Index li = local[static_cast<std::size_t>(i)];
    out.force[li] = f[i];
    for (int j = 0; j < 6; ++j) {
      const Index lj = local[static_cast<std::size_t>(j)];
      out.d_force_d_q(li, lj) = df_dq(i, j);
      out.d_force_d_qdot(li, lj) = df_dv(i, j);
    }
  }
  out.touched.insert(out.touched.end(), local.begin() + 2, local.end());
  if (has_torque_) {
    out.force[2] = torque;
    for (int i = 0; i < 6; ++i) {
      const Index li = local[static_cast<std::size_t>(i)];
      out.d_force_d_q(2, li) = dt_dq[i];
      out.d_force_d_qdot(2, li) = dt_dv[i];
      out.d_force_d_qdot(li, 2) = df_dtwist[i];
    }
    out.d_force_d_qdot(2, 2) = dt_dtwist;
  }
}

std::vector<Eigen::Vector2d> RingRadialGap::clearance_outline() const {
  std::vector<Eigen::Vector2d> points;  // a point a degree, the first repeated last
  for (int k = 0; k <= 360; ++k) {
    const double a = k * std::numbers::pi / 180;
    const CasingRing::Share sh = ring_.at(a);
    const double radius =
        p_.clearance + (1 - sh.s) * node_change_[sh.a] + sh.s * node_change_[sh.b];
    points.push_back(p_.casing_offset + radius * Eigen::Vector2d(std::cos(a), std::sin(a)));
  }
  return points;
}

}  // namespace rubdyn
