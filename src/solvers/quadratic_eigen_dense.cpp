// Dense eigen-solves kept in one translation unit: Eigen's eigensolvers are heavy to compile.
#include <fmt/format.h>
#include <Eigen/Cholesky>
#include <Eigen/Eigenvalues>
#include <cmath>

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
  // State (x, ẋ/s) with s = ω_max ≈ √max K̃_ii: both off-diagonal blocks then have norm ≈ ω_max
  // instead of 1 and ω_max². QR's absolute eigenvalue error is ε‖A‖, so with stiff clamps
  // (ω_max² ≈ 1e13) this gains about six digits on the low modes.
  const Matrix k_scaled = scale(stiffness);
  const double s = std::sqrt(std::max(k_scaled.diagonal().cwiseAbs().maxCoeff(), 1e-300));
  Matrix a = Matrix::Zero(2 * n, 2 * n);
  a.topRightCorner(n, n).diagonal().setConstant(s);
  a.bottomLeftCorner(n, n) = -k_scaled / s;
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
