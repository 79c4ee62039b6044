// A model's linear matrices condensed onto boundary nodes (Guyan's static reduction): the
// interior DOFs I follow the boundary DOFs B statically, q_I = −K_II⁻¹ K_IB q_B, so with
// T = [I; −K_II⁻¹ K_IB] the reduced matrices are Tᵀ X T — K_BB − K_BI K_II⁻¹ K_IB for the
// stiffness, exact in statics, and exact in dynamics where the interior carries no mass. This is
// how a pylon or an engine goes to another team's model as matrices on its attachment points.
#pragma once

#include <vector>

#include "rubdyn/analysis/linear_system.hpp"

namespace rubdyn {

struct GuyanReduction {
  std::vector<Index> nodes;  ///< the boundary node positions, in the order given
  /// The boundary DOFs (global), each node's free independent DOFs in order; the matrices' rows.
  std::vector<Index> dofs;
  Matrix stiffness, mass, damping;  ///< on `dofs`
};

/// Reduces `system` at spin speed Ω (rad/s: K(Ω), and C(Ω) + Ω G in the damping) onto the
/// free DOFs of `boundary` (node positions). Throws ModelError for a boundary node that follows
/// a rigid link or constraint or is listed twice, or when the interior is not held (K_II singular:
/// a free part of the model no boundary DOF reaches).
GuyanReduction guyan_reduce(const RotorModel& model, const LinearRotorSystem& system,
                            const std::vector<Index>& boundary, double speed = 0);

/// The model condensed onto `kept` (node positions), at rest: a model of those nodes only, in
/// that order, their fixed DOFs kept, whose one matrix element (named `name`) holds the reduced
/// stiffness, mass and damping (the damping model's too: the new model has none of its own).
/// NASTRAN's OMIT. Rigid links and constraints act through the matrices; a kept node must have
/// no dependent DOF. Throws ModelError for a model whose elements spin (the condensed model would
/// lose their gyroscopic terms), and guyan_reduce's errors.
RotorModel condensed_model(const RotorModel& model, const std::vector<Index>& kept,
                           const std::string& name);

}  // namespace rubdyn
