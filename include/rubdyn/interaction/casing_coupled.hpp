// An interaction between a rotor node and a casing node of the structure: any force element
// written against a rigid casing (gap ring, bladed disk, nonlinear spring) made to act on the
// rotor's motion relative to the casing node, which takes the opposite load. Contact loads then
// flow into the casing and its mounts.
#pragma once

#include <memory>

#include "rubdyn/interaction/force_element.hpp"

namespace rubdyn {

class CasingCoupled final : public ForceElement {
 public:
  /// `inner` acts on rotor DOFs (its dofs()); `casing_node` (a node position) supplies the same
  /// DOF kinds (ux, uy, rz, ...) for the relative motion q_rotor − q_casing and takes −f.
  /// Throws ModelError if the casing node is the rotor's.
  CasingCoupled(std::shared_ptr<const ForceElement> inner, Index casing_node);

  std::string_view kind() const override { return inner_->kind(); }
  int contact_points() const override { return inner_->contact_points(); }
  /// The casing moves: no steady rotor-frame equilibrium to solve for.
  bool axisymmetric() const override { return false; }
  std::vector<Eigen::Vector2d> clearance_outline() const override {
    return inner_->clearance_outline();
  }
  const ForceElement& inner() const { return *inner_; }

 private:
  void do_evaluate(const KinematicState& state, const Vector& q, const Vector& qdot,
                   ForceContribution& out) const override;
  std::shared_ptr<const ForceElement> inner_;
};

}  // namespace rubdyn
