// A rotor's transient system reduced by Craig–Bampton (docs/theory.md §5.9): the DOFs that the
// force elements touch, those with a load that changes in time and those asked for (the
// supports') stay physical (the boundary B); the others (the interior I) move as `modes`
// fixed-interface modes of (K_II, M_II) plus the static constraint modes −K_II⁻¹ K_IB and one
// static correction for the constant loads:
//
//     q = T z,  z = [η; u_B],  T = [[Φ, Ψ, s], [0, I, 0]] in (I, B) order,
//
// and M, C₀, G, K₀, Kst become Tᵀ X T. A rub then acts on the physical u_B, its tangent on
// those coordinates alone (the integrator's low-rank update), and a step costs O(r²) with
// r = modes + |B| + 1 instead of the full model's sparse solve.
#pragma once

#include <vector>

#include "rubdyn/analysis/rotor_transient_system.hpp"
#include "rubdyn/solvers/second_order_system.hpp"

namespace rubdyn {

class ReducedTransientSystem final : public SecondOrderSystem {
 public:
  /// Reduces `full` (which must outlive this object) to `modes` interior modes; `kept` lists
  /// further active DOFs to keep physical (a support's, whose load a high mode carries). Throws
  /// ModelError for a free spin (its torques need the whole state), for a model whose interior
  /// is not held by supports (K_II singular) or when `modes` is not in 1 … |I| − 1.
  ReducedTransientSystem(const RotorTransientSystem& full, int modes,
                         const std::vector<Index>& kept = {});

  Index size() const override { return static_cast<Index>(basis_.cols()); }
  const SparseMatrix& mass() const override { return mass_; }
  const SparseMatrix& damping() const override { return damping_; }
  const SparseMatrix& varying_damping() const override { return gyroscopic_; }
  const SparseMatrix& stiffness() const override { return stiffness_; }
  const SparseMatrix& varying_stiffness() const override { return spin_acceleration_; }
  double damping_scale(double t) const override { return full_.damping_scale(t); }
  double stiffness_scale(double t) const override { return full_.stiffness_scale(t); }
  /// Tᵀ f(t).
  void external_force(double t, Vector& force) const override;
  /// The full system's force elements at the physical u_B (they read their own DOFs only).
  bool add_nonlinear_force(double t, const Vector& z, const Vector& zdot, Vector& force,
                           NonlinearTangent* tangent) const override;
  bool nonlinear() const override { return full_.nonlinear(); }
  std::vector<std::pair<Index, Index>> nonlinear_pattern() const override;
  std::vector<double> breakpoints() const override { return full_.breakpoints(); }

  /// The full (active-DOF) values of `z` at the active DOFs `rows` into `out` (size of the full
  /// system; other entries are left as they are): r multiplications a row.
  void expand_rows(const Vector& z, const std::vector<Index>& rows, Vector& out) const;
  /// T z on every active DOF.
  Vector expand(const Vector& z) const { return basis_ * z; }
  /// The active DOFs kept physical, and the count of interior modes.
  const std::vector<Index>& boundary() const { return boundary_; }
  int modes() const { return modes_; }

 private:
  const RotorTransientSystem& full_;
  int modes_;
  std::vector<Index> boundary_;  // active DOFs of B, in the order of z's tail
  std::vector<Index> position_;  // of each active DOF in z if it is on B, else −1
  Matrix basis_;                 // T, active DOFs × r
  SparseMatrix mass_, damping_, gyroscopic_, stiffness_, spin_acceleration_;
  std::vector<Index> varying_;  // active DOFs whose load changes in time (all on B)
  Vector constant_projected_;   // Tᵀ f_constant
  // Work vectors of the full system's size for its forces: one integration at a time.
  mutable Vector full_q_, full_v_, full_f_;
  mutable NonlinearTangent tangent_;
};

}  // namespace rubdyn
