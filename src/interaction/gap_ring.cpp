#include "rubdyn/interaction/gap_ring.hpp"

#include <fmt/format.h>
#include <Eigen/LU>

#include <algorithm>
#include <array>

#include <cmath>
#include <numbers>

#include "rubdyn/core/error.hpp"

namespace rubdyn {

namespace {

// The rotor node's ux, uy, then each ring node's.
std::vector<Index> ring_dofs(Index node, const std::optional<CasingRing>& ring) {
  std::vector<Index> d = {global_dof(node, Dof::Ux), global_dof(node, Dof::Uy)};
  if (ring)
    for (Index r : ring->nodes()) {
      if (r == node)
        throw ModelError(fmt::format("the casing ring holds the rotor node (position {})", node));
      d.push_back(global_dof(r, Dof::Ux));
      d.push_back(global_dof(r, Dof::Uy));
    }
  return d;
}

}  // namespace

GapRing::GapRing(std::string name, Index node, GapRingParameters parameters,
                 std::optional<CasingRing> ring)
    : ForceElement(std::move(name), ring_dofs(node, ring)),
      p_(std::move(parameters)),
      law_{p_.closed_stiffness, p_.exponent, p_.force_table, p_.contact_damping},
      ring_(std::move(ring)) {
  if (p_.count < 1 || p_.count > 100000)
    throw ModelError("gap ring: expected 1 to 100000 gap elements");
  if (!(p_.friction >= 0)) throw ModelError("gap ring: friction must be >= 0");
  law_.check("gap ring");
  if (!(p_.open_stiffness >= 0) || !(p_.opening >= 0))
    throw ModelError("gap ring: KB and U0 must be >= 0");
  if (!p_.casing_offset.allFinite()) throw ModelError("gap ring: the casing offset must be finite");
  for (int i = 0; i < p_.count; ++i) {
    const double theta = p_.start_angle + 2.0 * std::numbers::pi * i / p_.count;
    openings_.push_back(p_.opening + p_.profile.at(theta).change);
    if (!(openings_.back() >= 0))
      throw ModelError("gap ring: the casing profile closes an element's opening (U0 + Δ < 0)");
    if (ring_) shares_.push_back(ring_->at(theta));
  }
  if (!(p_.radius >= 0)) throw ModelError("gap ring: the rotor's radius must be >= 0");
  if (p_.wear.law != RubStripParameters::Law::None) {
    if (p_.count < 3) throw ModelError("gap ring: a rub strip needs 3 gap elements or more");
    RubStripParameters w = p_.wear;
    w.sectors = p_.count;  // worn at the elements' own angles
    w.first_angle = p_.start_angle;
    if (w.radius == 0) w.radius = p_.radius;
    strip_ = RubStrip(w, "gap ring");
  }
}

GapRing::ElementMotion GapRing::element_motion(int i, const Vector& q, const Vector& qdot) const {
  const double theta = p_.start_angle + 2.0 * std::numbers::pi * i / p_.count;
  // Relative to the ring's centre: a constant shift leaves every tangent as it is.
  ElementMotion m{Eigen::Vector2d(q[0], q[1]) - p_.casing_offset, Eigen::Vector2d(qdot[0], qdot[1]),
                  Eigen::Vector2d(std::cos(theta), std::sin(theta))};
  if (ring_) {  // relative to the chord at θ_i, its nodes at local a and b with weights w
    const CasingRing::Share& sh = shares_[static_cast<std::size_t>(i)];
    m.nodes = {std::pair{2 + 2 * static_cast<Index>(sh.a), 1 - sh.s},
               std::pair{2 + 2 * static_cast<Index>(sh.b), sh.s}};
    for (const auto& [at, w] : m.nodes) {
      m.u -= w * q.segment<2>(at);
      m.ud -= w * qdot.segment<2>(at);
    }
  }
  return m;
}

std::vector<std::string> GapRing::step_warnings(const KinematicState& start, double h, bool) const {
  return strip_.step_warnings(fmt::format("gap ring \"{}\"'s rub strip", name()), h, law_,
                              start.speed * strip_.parameters().radius);
}

void GapRing::advance_state(const KinematicState& state, const Vector& q, const Vector& qdot,
                            double h, const Vector& accepted, Vector& next) const {
  next = accepted;
  if (!strip_.wears()) return;
  // Each element closed into the unworn strip beyond its worn depth at the step's end wears it;
  // the wear's work is the elastic energy of the penetration it removed.
  const double slip = state.speed * strip_.parameters().radius;
  double work = 0;
  for (int i = 0; i < p_.count; ++i) {
    const ElementMotion m = element_motion(i, q, qdot);
    const double du = m.u.dot(m.n), rate = m.ud.dot(m.n);
    const double raw = du - openings_[static_cast<std::size_t>(i)];
    if (!(raw > strip_.depth_at(accepted, i))) continue;
    const double worn = strip_.force_depth_at(accepted, i), before = raw - worn;
    const double kb = p_.open_stiffness;
    const double normal =
        before > 0 ? law_.at(before, rate).force + kb * (openings_[i] + worn) : 0.0;
    strip_.wear_at(i, raw, normal, slip, h, next);
    // The element's energy at δ beyond its opening U' is ½ KB δ² + V(δ − U') − ½ KB (δ − U')²:
    // a wider opening releases the last two terms' change.
    const double after = raw - strip_.force_depth_at(next, i);
    const auto closed = [&](double d) {
      return d > 0 ? law_.potential(d) - 0.5 * kb * d * d : 0.0;
    };
    work += closed(before) - closed(after);
  }
  next[next.size() - 1] += work;
}

void GapRing::do_evaluate(const KinematicState& state, const Vector& q, const Vector& qdot,
                          ForceContribution& out) const {
  evaluate_gaps(state, q, qdot, nullptr, out);
}

void GapRing::do_evaluate_in_state(const KinematicState& state, const Vector& q, const Vector& qdot,
                                   const Vector& element_state, ForceContribution& out) const {
  evaluate_gaps(state, q, qdot, strip_.wears() ? &element_state : nullptr, out);
}

void GapRing::evaluate_gaps(const KinematicState& state, const Vector& q, const Vector& qdot,
                            const Vector* wear, ForceContribution& out) const {
  const double mu = state.speed > 0 ? p_.friction : 0.0;  // against spin: needs spin
  if (ring_) out.touched = {0, 1};
  for (int i = 0; i < p_.count; ++i) {
    const ElementMotion m = element_motion(i, q, qdot);
    const Eigen::Vector2d &u = m.u, &ud = m.ud, &n = m.n, t(-n.y(), n.x());
    const auto& nodes = m.nodes;
    // A worn strip opens the element by its depth there (the whole strip, immediate wear).
    const double du = u.dot(n), opening = openings_[static_cast<std::size_t>(i)] +
                                          (wear ? strip_.force_depth_at(*wear, i) : 0.0);
    Eigen::Vector2d f;
    Eigen::Matrix2d dq, dv = Eigen::Matrix2d::Zero();
    if (du > opening) {
      // Closed: F = N(δ_u − U0, δ̇_u) + KB U0 in compression (KA (δ_u − U0) + KB U0 for the
      // linear law), friction −μ F t.
      const ContactLaw::Value law = law_.at(du - opening, ud.dot(n));
      const double force = law.force + p_.open_stiffness * opening;
      f = -force * n - mu * force * t;
      dq = -law.d_penetration * (n + mu * t) * n.transpose();
      dv = -law.d_rate * (n + mu * t) * n.transpose();
      out.dissipated_power += mu * force * t.dot(ud) + law.dissipated_power;
      ++out.contacts;
      out.max_penetration = std::max(out.max_penetration, du - opening);
    } else if (p_.open_stiffness > 0) {
      f = -p_.open_stiffness * du * n;
      dq = -p_.open_stiffness * n * n.transpose();
    } else {
      continue;
    }
    out.active = true;
    out.force.head<2>() += f;
    out.d_force_d_q.topLeftCorner<2, 2>() += dq;
    out.d_force_d_qdot.topLeftCorner<2, 2>() += dv;
    if (!ring_) continue;
    // The reaction −w f on each node; the ring's motion enters as −w u.
    for (const auto& [at, w] : nodes) {
      out.force.segment<2>(at) -= w * f;
      out.d_force_d_q.block<2, 2>(0, at) -= w * dq;
      out.d_force_d_qdot.block<2, 2>(0, at) -= w * dv;
      out.d_force_d_q.block<2, 2>(at, 0) -= w * dq;
      out.d_force_d_qdot.block<2, 2>(at, 0) -= w * dv;
      for (const auto& [other, wo] : nodes) {
        out.d_force_d_q.block<2, 2>(at, other) += w * wo * dq;
        out.d_force_d_qdot.block<2, 2>(at, other) += w * wo * dv;
      }
      for (Index c : {at, at + 1})
        if (std::find(out.touched.begin(), out.touched.end(), c) == out.touched.end())
          out.touched.push_back(c);
    }
  }
}

std::vector<Eigen::Vector2d> GapRing::clearance_outline() const {
  if (p_.count < 3) return {};
  // The N-gon whose sides lie at each element's opening along its axis: corner k where the lines
  // x·n_k = U_k and x·n_{k+1} = U_{k+1} meet (midway between the elements for a round casing).
  std::vector<Eigen::Vector2d> points;
  const auto axis = [&](int i) {
    const double theta = p_.start_angle + 2.0 * std::numbers::pi * i / p_.count;
    return Eigen::Vector2d(std::cos(theta), std::sin(theta));
  };
  for (int k = 0; k <= p_.count; ++k) {
    const int a = k % p_.count, b = (k + 1) % p_.count;
    Eigen::Matrix2d lines;
    lines.row(0) = axis(a).transpose();
    lines.row(1) = axis(b).transpose();
    const Eigen::Vector2d corner =
        lines.inverse() * Eigen::Vector2d(openings_[static_cast<std::size_t>(a)],
                                          openings_[static_cast<std::size_t>(b)]);
    points.push_back(p_.casing_offset + corner);
  }
  return points;
}

}  // namespace rubdyn
