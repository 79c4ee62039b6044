// A spring and damper on one DOF of a node, to ground or to one DOF of another (or the same)
// node: NASTRAN's CELAS1/CELAS2 and CDAMP1/CDAMP2. The force is k (q_a − q_b) + c (q̇_a − q̇_b).
#pragma once

#include <optional>

#include "rubdyn/elements/element.hpp"

namespace rubdyn {

struct ScalarDof {
  Index node = 0;  ///< node position in the model
  Dof dof = Dof::Ux;
};

class ScalarSpring final : public Element {
 public:
  /// `b` std::nullopt: to ground. `stiffness` (force/length or moment/rad) and `damping`
  /// (force·s/length) may be negative (NASTRAN allows it), but must be finite; throws
  /// ModelError if `a` and `b` are the same DOF.
  ScalarSpring(ScalarDof a, std::optional<ScalarDof> b, double stiffness, double damping);
  std::string_view kind() const override { return "scalar_spring"; }
  Matrix stiffness() const override { return expand(stiffness_); }
  Matrix damping() const override { return expand(damping_); }
  const ScalarDof& end_a() const { return a_; }
  const std::optional<ScalarDof>& end_b() const { return b_; }  ///< std::nullopt: ground
  double spring_stiffness() const { return stiffness_; }
  double spring_damping() const { return damping_; }

 private:
  Matrix expand(double k) const;
  ScalarDof a_;
  std::optional<ScalarDof> b_;
  int local_a_ = 0;
  int local_b_ = -1;  ///< -1: to ground
  double stiffness_;
  double damping_;
};

}  // namespace rubdyn
