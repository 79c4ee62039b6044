#include "rubdyn/analysis/static_analysis.hpp"

#include <fmt/format.h>
#include <Eigen/SparseCholesky>

#include "rubdyn/core/error.hpp"

namespace rubdyn {

Vector gravity_load(const LinearRotorSystem& system, const Eigen::Vector3d& acceleration) {
  Vector field = Vector::Zero(system.size());
  for (Index i = 0; i < system.size(); i += kDofsPerNode) field.segment<3>(i) = acceleration;
  return system.mass * field;
}

Vector static_deflection(const RotorModel& model, const LinearRotorSystem& system,
                         const Vector& load) {
  Eigen::SimplicialLDLT<SparseMatrix> ldlt(system.stiffness);
  if (ldlt.info() != Eigen::Success) throw SolverError("factorisation of K failed");
  // A pivot near zero (relative to the largest) means a DOF that nothing restrains.
  const Vector d = ldlt.vectorD();
  const double dmax = d.cwiseAbs().maxCoeff();
  for (Index i = 0; i < d.size(); ++i) {
    if (d[i] <= 1e-13 * dmax) {
      const Index dof = ldlt.permutationPinv().indices()[i];
      throw ModelError(fmt::format(
          "the model is not restrained for a static solve: {} (and possibly others) can move "
          "freely; add a support",
          model.describe_dof(dof)));
    }
  }
  Vector q = ldlt.solve(load);
  if (ldlt.info() != Eigen::Success || !q.allFinite()) throw SolverError("static solve failed");
  return q;
}

}  // namespace rubdyn
