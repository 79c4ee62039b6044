#include "rubdyn/interaction/nonlinear_spring.hpp"

namespace rubdyn {

NonlinearSpring::NonlinearSpring(std::string name, Index node, double k1, double k3)
    : ForceElement(std::move(name), {global_dof(node, Dof::Ux), global_dof(node, Dof::Uy)}),
      k1_(k1),
      k3_(k3) {}

void NonlinearSpring::do_evaluate(const KinematicState&, const Vector& q, const Vector&,
                                  ForceContribution& out) const {
  for (Index i = 0; i < 2; ++i) {
    out.force[i] = -(k1_ * q[i] + k3_ * q[i] * q[i] * q[i]);
    out.d_force_d_q(i, i) = -(k1_ + 3.0 * k3_ * q[i] * q[i]);
  }
  out.active = true;
}

}  // namespace rubdyn
