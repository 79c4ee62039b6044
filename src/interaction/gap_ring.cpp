#include "rubdyn/interaction/gap_ring.hpp"

#include <Eigen/LU>

#include <cmath>
#include <numbers>

#include "rubdyn/core/error.hpp"

namespace rubdyn {

GapRing::GapRing(std::string name, Index node, GapRingParameters parameters)
    : ForceElement(std::move(name), {global_dof(node, Dof::Ux), global_dof(node, Dof::Uy)}),
      p_(std::move(parameters)),
      law_{p_.closed_stiffness, p_.exponent, p_.force_table, p_.contact_damping} {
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
  }
}

void GapRing::do_evaluate(const KinematicState& state, const Vector& q, const Vector& qdot,
                          ForceContribution& out) const {
  const double mu = state.speed > 0 ? p_.friction : 0.0;  // against spin: needs spin
  // Relative to the ring's centre: a constant shift leaves every tangent as it is.
  const Eigen::Vector2d u = Eigen::Vector2d(q[0], q[1]) - p_.casing_offset, ud(qdot[0], qdot[1]);
  for (int i = 0; i < p_.count; ++i) {
    const double theta = p_.start_angle + 2.0 * std::numbers::pi * i / p_.count;
    const Eigen::Vector2d n(std::cos(theta), std::sin(theta)), t(-n.y(), n.x());
    const double du = u.dot(n), opening = openings_[static_cast<std::size_t>(i)];
    if (du > opening) {
      // Closed: F = N(δ_u − U0, δ̇_u) + KB U0 in compression (KA (δ_u − U0) + KB U0 for the
      // linear law), friction −μ F t.
      const ContactLaw::Value law = law_.at(du - opening, ud.dot(n));
      const double f = law.force + p_.open_stiffness * opening;
      out.force += -f * n - mu * f * t;
      out.d_force_d_q += -law.d_penetration * (n + mu * t) * n.transpose();
      out.d_force_d_qdot += -law.d_rate * (n + mu * t) * n.transpose();
      out.dissipated_power += mu * f * t.dot(ud) + law.dissipated_power;
      out.active = true;
      ++out.contacts;
      out.max_penetration = std::max(out.max_penetration, du - opening);
    } else if (p_.open_stiffness > 0) {
      out.force += -p_.open_stiffness * du * n;
      out.d_force_d_q += -p_.open_stiffness * n * n.transpose();
      out.active = true;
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
