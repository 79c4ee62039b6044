// Dense eigen-solves kept in one translation unit: Eigen's eigensolvers are heavy to compile.
#include <fmt/format.h>
#include <Eigen/Cholesky>
#include <Eigen/Eigenvalues>
#include <Eigen/LU>
#include <cmath>

#include "rubdyn/core/error.hpp"
#include "rubdyn/solvers/quadratic_eigen.hpp"

namespace rubdyn {

namespace {

// Powers of two s_i that bring every DOF's K_ii + M_ii near 1. The same rotor in m, mm or µm has
// translations and rotations whose entries differ by the length unit squared; unscaled, the QR
// iteration below (which does not balance) keeps only ~5 digits in µm. Powers of two make
// W M W, W C W, W K W exact (W = diag(s)), and the state matrix is similar to the unscaled one.
Vector unit_scaling(const Matrix& mass, const Matrix& stiffness) {
  Vector s(mass.rows());
  for (Index i = 0; i < s.size(); ++i) {
    const double d = std::abs(stiffness(i, i)) + std::abs(mass(i, i));
    s[i] = d > 0 && std::isfinite(d) ? std::exp2(std::round(-0.5 * std::log2(d))) : 1.0;
  }
  return s;
}

}  // namespace

QuadraticEigenResult solve_quadratic_eigen_dense(const Matrix& mass_in, const Matrix& damping_in,
                                                 const Matrix& stiffness_in) {
  const Index n = mass_in.rows();
  // NaN or inf (an overflowing speed times G) would be reported below as "singular".
  if (!mass_in.allFinite() || !damping_in.allFinite() || !stiffness_in.allFinite())
    throw ModelError(
        "the matrices M, C + ΩG, K hold non-finite numbers (inf or NaN): a speed or an input is "
        "too large for double precision");
  const Vector s = unit_scaling(mass_in, stiffness_in);
  const auto scaled = [&](const Matrix& a) -> Matrix {
    return s.asDiagonal() * a * s.asDiagonal();
  };
  const Matrix mass = scaled(mass_in), damping = scaled(damping_in),
               stiffness = scaled(stiffness_in);
  // M may be singular (a massless shaft): its DOFs then give infinite eigenvalues, μ = 0 below,
  // which are dropped. A DOF with neither mass nor stiffness makes every shift singular.
  // Shift-and-invert in dense form. QR on the state matrix A itself has an absolute eigenvalue
  // error of about ε ω_max²/ω, so a stiff clamp or a very light DOF (ω_max ≈ 1e7…1e10) would
  // blur the low modes that matter. The inverse B = (A − σ𝔅)⁻¹𝔅 turns them into the largest
  // eigenvalues μ = 1/(λ − σ), found to relative accuracy ε. With P = K + σD + σ²M:
  // B = [U; V], U = −P⁻¹ [D + σM, M], V = [I 0] + σU.
  double sigma = -1.0;  // 1/s: a small negative shift keeps P regular for a free rotor
  Eigen::PartialPivLU<Matrix> lu;
  for (int attempt = 0;; ++attempt) {
    lu.compute(stiffness + sigma * damping + sigma * sigma * mass);
    if (lu.rcond() > 1e-13) break;
    if (attempt == 5) throw SolverError("K + σD + σ²M is singular for every shift tried");
    sigma *= 7.3;  // an eigenvalue sits at the shift: move away from it
  }
  Matrix b(2 * n, 2 * n);
  b.topLeftCorner(n, n) = -lu.solve(damping + sigma * mass);
  b.topRightCorner(n, n) = -lu.solve(mass);
  b.bottomRows(n) = sigma * b.topRows(n);
  b.bottomLeftCorner(n, n).diagonal().array() += 1.0;

  Eigen::EigenSolver<Matrix> solver(b, true);
  if (solver.info() != Eigen::Success)
    throw SolverError("dense eigenvalue solver did not converge");
  // The infinite eigenvalues of a singular M come out as μ of round-off size (a Jordan block at
  // 0 splits into ±√ε): far below every finite one's 1/|λ − σ|.
  const ComplexVector mu = solver.eigenvalues();
  const double largest = mu.cwiseAbs().maxCoeff();
  std::vector<Index> kept;
  for (Index j = 0; j < mu.size(); ++j)
    if (std::abs(mu[j]) > 1e-12 * largest) kept.push_back(j);
  QuadraticEigenResult result;
  result.values.resize(static_cast<Index>(kept.size()));
  result.vectors.resize(n, static_cast<Index>(kept.size()));
  for (std::size_t k = 0; k < kept.size(); ++k) {
    const auto c = static_cast<Index>(k);
    result.values[c] = 1.0 / mu[kept[k]] + sigma;
    result.vectors.col(c) = s.asDiagonal() * solver.eigenvectors().col(kept[k]).topRows(n);
    const double norm = result.vectors.col(c).norm();
    if (norm > 0) result.vectors.col(c) /= norm;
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
