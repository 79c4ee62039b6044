// One one-dimensional gap element between a node and ground or a second node (NASTRAN's CGAP,
// theory.md §6.12), along a fixed unit direction n (from the first node towards the second).
// With the closing displacement δ = (u_a − u_b)·n the compressive force is KB δ while open
// (δ < U0) and KA (δ − U0) + KB U0 once closed (continuous at δ = U0, the law of CGAP and of a
// gap ring's elements); the first node takes −F n, the second +F n.
#pragma once

#include "rubdyn/interaction/force_element.hpp"

namespace rubdyn {

struct GapElementParameters {
  /// n, the axis along which the gap closes, from the first node towards the second (any
  /// length: it is normalised; not zero).
  Eigen::Vector3d direction = Eigen::Vector3d::UnitX();
  double opening = 0;           ///< U0 (length): the gap open at rest; 0: just closed
  double closed_stiffness = 0;  ///< KA (force/length), > 0
  double open_stiffness = 0;    ///< KB (force/length), ≥ 0
};

class GapElement final : public ForceElement {
 public:
  /// Acts on the translations of node position `node` (those n has a component on); relative to
  /// a second node through CasingCoupled. Throws ModelError for a zero direction, KA ≤ 0,
  /// KB < 0 or KB > KA.
  GapElement(std::string name, Index node, GapElementParameters parameters);
  std::string_view kind() const override { return "gap_element"; }
  int contact_points() const override { return 1; }
  const GapElementParameters& parameters() const { return p_; }
  /// The compressive force F (force) at closing displacement δ (length).
  double compression(double closing) const;

 private:
  void do_evaluate(const KinematicState& state, const Vector& q, const Vector& qdot,
                   ForceContribution& out) const override;
  GapElementParameters p_;
  Eigen::Vector3d n_;
  std::vector<double> components_;  ///< n's components on dofs()
};

}  // namespace rubdyn
