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
  std::vector<Index> nodes;  ///< the boundary node positions, in the order given (if by nodes)
  /// The boundary DOFs (model DOF indices): the matrices' rows and columns, in order.
  std::vector<Index> dofs;
  Matrix stiffness, mass, damping;  ///< on `dofs`
  std::vector<Index> interior;      ///< the condensed DOFs: the other free independent ones
  Matrix recovery;                  ///< Ψ = −K_II⁻¹ K_IB: q_interior = Ψ q_dofs
};

/// Reduces `system` at spin speed Ω (rad/s: K(Ω), and C(Ω) + Ω G in the damping) onto the
/// free DOFs of `boundary` (node positions). Throws ModelError for a boundary node that follows
/// a rigid link or constraint or is listed twice, or when the interior is not held (K_II singular:
/// a free part of the model no boundary DOF reaches).
GuyanReduction guyan_reduce(const RotorModel& model, const LinearRotorSystem& system,
                            const std::vector<Index>& boundary, double speed = 0);

/// The same onto the DOFs `boundary` (model DOF indices, free and independent, each once).
/// Throws ModelError for a DOF that is fixed, dependent, outside the model or given twice, and
/// when the interior is not held.
GuyanReduction guyan_reduce_dofs(const RotorModel& model, const LinearRotorSystem& system,
                                 const std::vector<Index>& boundary, double speed = 0);

/// The model condensed onto the DOFs `kept` (NASTRAN's a-set; free independent DOFs), at rest:
/// a model of the nodes that hold a kept DOF or lose none (all fixed or dependent), in the
/// model's order, whose one matrix element (named `name`) holds the reduced stiffness, mass and
/// damping (the damping model's too: the new model has none of its own). The nodes' fixed DOFs stay
/// fixed; their other DOFs, condensed or dependent on others, follow the kept DOFs as linear
/// constraints (Guyan's static recovery q_I = Ψ q_B; a rigid link's row through it). Spin inertias
/// (a deck rotor's grids) and the spools carry over onto the kept nodes. Throws ModelError for a
/// spin inertia's tilt (rx, ry) not kept, another spinning element (a shaft, a disk: the condensed
/// model would lose its gyroscopic terms), and guyan_reduce_dofs' errors.
RotorModel condensed_model(const RotorModel& model, const std::vector<Index>& kept,
                           const std::string& name);

}  // namespace rubdyn
