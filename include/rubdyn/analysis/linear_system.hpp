// The linear rotor equations M q̈ + (C + Ω G) q̇ + (K + Ω̇ Kst) q = f of SPEC §2, with the damping
// model of the rotor turned into the matrix C.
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
  /// The speed-dependent damping C + Ω G (Ω in rad/s).
  SparseMatrix damping_at(double speed) const { return damping + speed * gyroscopic; }
  /// H = a (K + Ω̇ Kst) + b (C + Ω G) + c M: the matrix an implicit time step factorises.
  SparseMatrix effective_matrix(double a, double b, double c, double speed,
                                double spin_acceleration_rate) const;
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

/// Frequency (rad/s) below which a mode counts as rigid-body: the eigenvalue error of ω² is about
/// machine-ε·ω_max², so ω ≲ √ε·ω_max cannot be told from zero; 1e-6·ω_max leaves a margin of
/// 100. ω_max is estimated from the diagonals as max √(K_ii / M_ii).
double rigid_body_threshold(const SparseMatrix& mass, const SparseMatrix& stiffness);

}  // namespace rubdyn
