#include "rubdyn/interaction/force_element.hpp"

#include <cassert>

namespace rubdyn {

void ForceElement::evaluate(const KinematicState& state, const Vector& q, const Vector& qdot,
                            ForceContribution& out) const {
  const auto n = static_cast<Index>(dofs_.size());
  assert(q.size() == n && qdot.size() == n);
  out.force.setZero(n);
  out.d_force_d_q.setZero(n, n);
  out.d_force_d_qdot.setZero(n, n);
  out.dissipated_power = 0;
  out.active = false;
  out.contacts = 0;
  out.max_penetration = 0;
  do_evaluate(state, q, qdot, out);
}

}  // namespace rubdyn
