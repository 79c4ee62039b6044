// Dense eigen-solves kept in one translation unit: Eigen's eigensolvers are heavy to compile.
#include <fmt/format.h>
#include <Eigen/Cholesky>
#include <Eigen/Eigenvalues>

#include "rubdyn/core/error.hpp"
#include "rubdyn/solvers/quadratic_eigen.hpp"

namespace rubdyn {

QuadraticEigenResult solve_quadratic_eigen_dense(const Matrix& mass, const Matrix& damping,
                                                 const Matrix& stiffness) {
  const Index n = mass.rows();
  // Symmetric scaling with M = L Lᵀ and x = Lᵀ q keeps the state matrix well balanced:
  // ẍ + L⁻¹ D L⁻ᵀ ẋ + L⁻¹ K L⁻ᵀ x = 0.
  Eigen::LLT<Matrix> llt(mass);
  if (llt.info() != Eigen::Success)
    throw ModelError("the mass matrix is not positive definite: every DOF needs mass or inertia");
  const auto L = llt.matrixL();
  auto scale = [&](const Matrix& a) {
    Matrix t = L.solve(a);                              // L⁻¹ A
    return Matrix(L.solve(t.transpose()).transpose());  // L⁻¹ A L⁻ᵀ
  };
  Matrix a = Matrix::Zero(2 * n, 2 * n);
  a.topRightCorner(n, n).setIdentity();
  a.bottomLeftCorner(n, n) = -scale(stiffness);
  a.bottomRightCorner(n, n) = -scale(damping);

  Eigen::EigenSolver<Matrix> solver(a, true);
  if (solver.info() != Eigen::Success)
    throw SolverError("dense eigenvalue solver did not converge");

  QuadraticEigenResult result;
  result.values = solver.eigenvalues();
  const ComplexMatrix x = solver.eigenvectors().topRows(n);
  // q = L⁻ᵀ x, column by column.
  const ComplexMatrix lt = llt.matrixU().toDenseMatrix().cast<Complex>();
  result.vectors = lt.triangularView<Eigen::Upper>().solve(x);
  for (Index j = 0; j < result.vectors.cols(); ++j) {
    const double norm = result.vectors.col(j).norm();
    if (norm > 0) result.vectors.col(j) /= norm;
  }
  return result;
}

UndampedModes solve_undamped_dense(const Matrix& mass, const Matrix& stiffness) {
  Eigen::GeneralizedSelfAdjointEigenSolver<Matrix> solver(stiffness, mass);
  if (solver.info() != Eigen::Success)
    throw ModelError(
        "undamped eigenproblem failed: the mass matrix must be positive definite (every DOF "
        "needs mass or inertia)");
  return {solver.eigenvalues(), solver.eigenvectors()};
}

}  // namespace rubdyn
