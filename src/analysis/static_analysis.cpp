#include "rubdyn/analysis/static_analysis.hpp"

#include <fmt/format.h>
#include <Eigen/SparseCholesky>
#include <Eigen/SparseLU>

#include "rubdyn/core/error.hpp"

namespace rubdyn {

Vector gravity_load(const LinearRotorSystem& system, const Eigen::Vector3d& acceleration) {
  Vector field = Vector::Zero(system.size());
  for (Index i = 0; i < system.size(); i += kDofsPerNode) field.segment<3>(i) = acceleration;
  return system.mass * field;
}

Vector static_deflection(const RotorModel& model, const LinearRotorSystem& system,
                         const Vector& load) {
  // Restraints are judged on the symmetric part: LDLᵀ reads one triangle only, and with strong
  // cross coupling (kyx² > kxx kyy) that triangle alone would be indefinite.
  const SparseMatrix symmetric =
      0.5 * (system.stiffness + SparseMatrix(system.stiffness.transpose()));
  Eigen::SimplicialLDLT<SparseMatrix> ldlt(symmetric);
  const auto unrestrained = [&](const Eigen::SimplicialLDLT<SparseMatrix>& f) -> Index {
    const Vector d = f.vectorD();
    const double dmax = d.cwiseAbs().maxCoeff();
    for (Index i = 0; i < d.size(); ++i)
      if (d[i] <= 1e-12 * dmax) return f.permutationPinv().indices()[i];
    return -1;
  };
  if (ldlt.info() != Eigen::Success || unrestrained(ldlt) >= 0) {
    // A zero pivot means a DOF that nothing restrains. To name one, factor K plus a tiny
    // diagonal (which always succeeds for K ≥ 0): the pivot that stays tiny points at it.
    SparseMatrix shifted = symmetric;
    const double kmax = system.stiffness.diagonal().cwiseAbs().maxCoeff();
    for (Index i = 0; i < shifted.rows(); ++i) shifted.coeffRef(i, i) += 1e-14 * kmax;
    Eigen::SimplicialLDLT<SparseMatrix> probe(shifted);
    const Index dof = probe.info() == Eigen::Success ? unrestrained(probe) : -1;
    throw ModelError(fmt::format(
        "the model is not restrained for a static solve: {} can move freely; add a support",
        dof >= 0 ? model.describe_dof(dof) : std::string("some DOF")));
  }
  // Cross-coupled supports (kxy ≠ kyx) make K non-symmetric; LDLᵀ reads one triangle only, so
  // such a K is solved by LU (the LDLᵀ above still served to detect missing restraints).
  const SparseMatrix asym = SparseMatrix(system.stiffness.transpose()) - system.stiffness;
  Vector q;
  if (asym.norm() > 1e-14 * system.stiffness.norm()) {
    Eigen::SparseLU<SparseMatrix> lu(system.stiffness);
    if (lu.info() != Eigen::Success) throw SolverError("LU of the non-symmetric K failed");
    q = lu.solve(load);
  } else {
    q = ldlt.solve(load);
  }
  if (!q.allFinite()) throw SolverError("static solve failed");
  return q;
}

}  // namespace rubdyn
