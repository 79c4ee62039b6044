// A hardening (Duffing) spring from a node to ground in x and y: f = −(k₁ u + k₃ u³) per
// direction. The simplest nonlinear force element; it proves the integrator's Newton iteration.
#pragma once

#include "rubdyn/interaction/force_element.hpp"

namespace rubdyn {

struct NonlinearSpringParameters {
  double k1 = 0;  ///< linear stiffness (force/length)
  double k3 = 0;  ///< cubic stiffness (force/length³)
};

class NonlinearSpring final : public ForceElement {
 public:
  /// k1 (force/length), k3 (force/length³), acting on the ux, uy DOFs of node position `node`.
  NonlinearSpring(std::string name, Index node, double k1, double k3);
  std::string_view kind() const override { return "nonlinear_spring"; }
  int contact_points() const override { return 0; }

 private:
  void do_evaluate(const KinematicState& state, const Vector& q, const Vector& qdot,
                   ForceContribution& out) const override;
  double k1_, k3_;
};

}  // namespace rubdyn
