#include "rubdyn/interaction/force_element.hpp"

#include <fmt/format.h>
#include <cmath>
#include <numbers>

#include "rubdyn/core/error.hpp"

namespace rubdyn {

void ForceElement::prepare(const Vector& q, const Vector& qdot, ForceContribution& out) const {
  const Index n = local_size();
  // A mis-sized vector (e.g. from a binding) must never read past the end.
  if (q.size() != n || qdot.size() != n) [[unlikely]]
    throw_wrong_size(q.size(), qdot.size());
  if (!out.touched.empty() && out.force.size() == n && out.d_force_d_q.rows() == n &&
      out.d_force_d_q.cols() == n && out.d_force_d_qdot.rows() == n &&
      out.d_force_d_qdot.cols() == n) {
    // Zero elsewhere already: clearing what the last evaluation touched is enough (a ring of
    // 64 nodes has 17 000 entries, a contact on it touches 49).
    for (Index i : out.touched) {
      out.force[i] = 0;
      for (Index j : out.touched) out.d_force_d_q(i, j) = out.d_force_d_qdot(i, j) = 0;
    }
    out.touched.clear();
  } else {
    out.force.setZero(n);
    out.d_force_d_q.setZero(n, n);
    out.d_force_d_qdot.setZero(n, n);
    out.touched.clear();
  }
  out.dissipated_power = 0;
  out.active = false;
  out.contacts = 0;
  out.max_penetration = 0;
}

void ForceElement::evaluate(const KinematicState& state, const Vector& q, const Vector& qdot,
                            ForceContribution& out) const {
  prepare(q, qdot, out);
  do_evaluate(state, q, qdot, out);
}

void ForceElement::evaluate(const KinematicState& state, const Vector& q, const Vector& qdot,
                            const Vector& element_state, ForceContribution& out) const {
  if (element_state.size() != state_size()) [[unlikely]]
    throw ModelError(fmt::format("{} \"{}\": expected a state of size {}, got {}", kind(), name_,
                                 state_size(), element_state.size()));
  prepare(q, qdot, out);
  do_evaluate_in_state(state, q, qdot, element_state, out);
}

void ForceElement::advance_state(const KinematicState&, const Vector&, const Vector&, double,
                                 const Vector& accepted, Vector& next) const {
  next = accepted;
}

void ForceElement::throw_wrong_size(Index q, Index qdot) const {
  throw ModelError(fmt::format("{} \"{}\": expected q and qdot of size {}, got {} and {}", kind(),
                               name_, local_size(), q, qdot));
}

std::vector<Eigen::Vector2d> circle_outline(double radius, const Eigen::Vector2d& centre) {
  std::vector<Eigen::Vector2d> points;
  points.reserve(361);
  for (int k = 0; k <= 360; ++k) {
    const double a = 2 * std::numbers::pi * k / 360;
    points.push_back(centre + radius * Eigen::Vector2d(std::cos(a), std::sin(a)));
  }
  return points;
}

}  // namespace rubdyn
