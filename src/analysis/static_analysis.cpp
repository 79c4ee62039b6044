#include "rubdyn/analysis/static_analysis.hpp"

#include <fmt/format.h>
#include <Eigen/SparseCholesky>
#include <Eigen/SparseLU>
#include <cmath>

#include "rubdyn/core/error.hpp"
#include "rubdyn/solvers/dof_partition.hpp"

namespace rubdyn {

Vector gravity_load(const LinearRotorSystem& system, const Eigen::Vector3d& acceleration) {
  Vector field = Vector::Zero(system.size());
  for (Index i = 0; i < system.size(); i += kDofsPerNode) field.segment<3>(i) = acceleration;
  return system.mass * field;
}

namespace {

// Solves K q = f on one block. Restraints are judged on the symmetric part scaled by
// D = diag(1/√K_ii): a pivot of D K D below 1e-12 is a DOF that nothing restrains, in any
// consistent units (unscaled, translations and rotations differ by the length unit squared).
Vector solve_block(const RotorModel& model, const SparseMatrix& k, const std::vector<Index>& dofs,
                   const Vector& f) {
  const auto name = [&](Index i) { return model.describe_dof(dofs[static_cast<std::size_t>(i)]); };
  const auto not_restrained = [&](Index i) {
    return ModelError(fmt::format(
        "the model is not restrained for a static solve: {} can move freely and is loaded; add "
        "a support",
        i >= 0 ? name(i) : std::string("some DOF")));
  };
  const Vector diagonal = k.diagonal();
  Vector d(diagonal.size());
  for (Index i = 0; i < d.size(); ++i) {
    if (!(diagonal[i] > 0)) throw not_restrained(i);
    d[i] = 1.0 / std::sqrt(diagonal[i]);
  }
  const SparseMatrix scaled = d.asDiagonal() * k * d.asDiagonal();
  // LDLᵀ reads one triangle only, and with strong cross coupling (kyx² > kxx kyy) that triangle
  // alone would be indefinite: the symmetric part.
  const SparseMatrix symmetric = 0.5 * (scaled + SparseMatrix(scaled.transpose()));
  Eigen::SimplicialLDLT<SparseMatrix> ldlt(symmetric);
  const auto unrestrained = [&](const Eigen::SimplicialLDLT<SparseMatrix>& factor) -> Index {
    const Vector pivots = factor.vectorD();
    for (Index i = 0; i < pivots.size(); ++i)
      if (pivots[i] <= 1e-12) return factor.permutationPinv().indices()[i];
    return -1;
  };
  if (ldlt.info() != Eigen::Success || unrestrained(ldlt) >= 0) {
    // To name the DOF, factor K plus a tiny diagonal (which always succeeds for K ≥ 0): the
    // pivot that stays tiny points at it.
    SparseMatrix shifted = symmetric;
    for (Index i = 0; i < shifted.rows(); ++i) shifted.coeffRef(i, i) += 1e-14;
    Eigen::SimplicialLDLT<SparseMatrix> probe(shifted);
    throw not_restrained(probe.info() == Eigen::Success ? unrestrained(probe) : -1);
  }
  // Cross-coupled supports (kxy ≠ kyx) make K non-symmetric: solved by LU (the LDLᵀ above still
  // served to detect missing restraints).
  const Vector scaled_load = d.cwiseProduct(f);
  Vector y;
  if ((SparseMatrix(scaled.transpose()) - scaled).norm() > 1e-14 * scaled.norm()) {
    Eigen::SparseLU<SparseMatrix> lu(scaled);
    if (lu.info() != Eigen::Success) throw SolverError("LU of the non-symmetric K failed");
    y = lu.solve(scaled_load);
  } else {
    y = ldlt.solve(scaled_load);
  }
  return d.cwiseProduct(y);
}

}  // namespace

Vector static_deflection(const RotorModel& model, const LinearRotorSystem& system,
                         const Vector& given) {
  const Vector load = system.to_independent(given);  // through the rigid links
  Vector q = Vector::Zero(system.size());
  for (const std::vector<Index>& dofs : system.blocks) {
    Vector f(static_cast<Index>(dofs.size()));
    for (std::size_t i = 0; i < dofs.size(); ++i) f[static_cast<Index>(i)] = load[dofs[i]];
    // A block that no load reaches stays at rest, restrained or not: a rotor written without
    // axial or torsional supports (as ROSS writes one) has free axial and torsional motions
    // that gravity does not move.
    if (f.isZero(0.0)) continue;
    const Vector block = solve_block(model, extract_block(system.stiffness, dofs), dofs, f);
    for (std::size_t i = 0; i < dofs.size(); ++i) q[dofs[i]] = block[static_cast<Index>(i)];
  }
  if (!q.allFinite()) throw SolverError("static solve failed");
  return system.expand(q);
}

}  // namespace rubdyn
