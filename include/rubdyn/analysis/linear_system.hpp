// The linear rotor equations M q̈ + (C + Ω G) q̇ + (K + Ω̇ Kst) q = f of theory.md §2.1, with the
// damping model of the rotor turned into the matrix C.
#pragma once

#include <optional>
#include <vector>

#include "rubdyn/core/types.hpp"
#include "rubdyn/model/rotor_model.hpp"

namespace rubdyn {

struct LinearRotorSystem {
  SparseMatrix mass;               ///< M
  SparseMatrix stiffness;          ///< K
  SparseMatrix damping;            ///< C: supports' dampers plus the damping model
  SparseMatrix gyroscopic;         ///< G (multiplies Ω q̇)
  SparseMatrix spin_acceleration;  ///< Kst (multiplies Ω̇ q)
  /// ω_ref used by structural damping (rad/s), when that model is chosen.
  std::optional<double> damping_reference_frequency;
  /// Independent DOF blocks (see solvers/dof_partition.hpp).
  std::vector<std::vector<Index>> blocks;

  Index size() const { return mass.rows(); }
};

/// Assembles the model and forms its damping. Structural damping without a given ω_ref, and
/// modal damping, solve the undamped modes at rest first.
LinearRotorSystem build_linear_system(const RotorModel& model);

/// Kinetic-energy shares of a DOF vector by motion type, weighted by the diagonal of M.
struct MotionShares {
  double lateral = 0.0;
  double axial = 0.0;
  double torsional = 0.0;
};
MotionShares motion_shares(const SparseMatrix& mass, const ComplexVector& shape);

/// True if `shape` is a rigid-body motion as far as double precision can tell: its strain energy
/// |qᴴKq| is below 1e-12 · max_i K_ii · ‖q‖². Round-off leaves about 1e-16 of that on a true
/// rigid motion; an elastic mode needs ω² qᴴMq below it, i.e. a restraint a trillion times softer
/// than the stiffest DOF. Judging the shape, not the frequency, keeps light DOFs (a massless
/// shaft, a stiff clamp) from blurring the line.
bool is_rigid_body(const SparseMatrix& stiffness, const ComplexVector& shape);

}  // namespace rubdyn
