// Sparse shift-and-invert eigen-solves through Spectra.
#include <Spectra/GenEigsRealShiftSolver.h>
#include <Spectra/MatOp/SparseSymMatProd.h>
#include <Spectra/MatOp/SymShiftInvert.h>
#include <Spectra/SymGEigsShiftSolver.h>
#include <fmt/format.h>
#include <Eigen/SparseCholesky>
#include <Eigen/SparseLU>
#include <algorithm>
#include <cmath>

#include "rubdyn/core/error.hpp"
#include "rubdyn/solvers/quadratic_eigen.hpp"

namespace rubdyn {
namespace {

// y = (A − σB)⁻¹ B x for the state form B ż = A z, z = (q, q̇), A = [0 I; −K −D],
// B = [I 0; 0 M]. Eliminating q̇ leaves one n×n solve with P(σ) = K + σD + σ²M:
// u = −P⁻¹ (M x₂ + (D + σM) x₁), v = x₁ + σu.
class QuadraticShiftInvertOp {
 public:
  using Scalar = double;

  QuadraticShiftInvertOp(const SparseMatrix& m, const SparseMatrix& d, const SparseMatrix& k)
      : m_(m), d_(d), k_(k), n_(m.rows()) {}

  Index rows() const { return 2 * n_; }
  Index cols() const { return 2 * n_; }

  void set_shift(double sigma) {
    sigma_ = sigma;
    SparseMatrix p = k_ + sigma * d_ + (sigma * sigma) * m_;
    p.makeCompressed();
    lu_.analyzePattern(p);
    lu_.factorize(p);
    if (lu_.info() != Eigen::Success)
      throw SolverError(fmt::format(
          "sparse LU of K + σD + σ²M failed at shift σ = {} 1/s ({}); choose another shift", sigma,
          lu_.lastErrorMessage()));
    d_plus_sigma_m_ = d_ + sigma * m_;
  }

  void perform_op(const double* x_in, double* y_out) const {
    Eigen::Map<const Vector> x1(x_in, n_), x2(x_in + n_, n_);
    Eigen::Map<Vector> u(y_out, n_), v(y_out + n_, n_);
    const Vector rhs = m_ * x2 + d_plus_sigma_m_ * x1;
    u = -lu_.solve(rhs);
    v = x1 + sigma_ * u;
  }

 private:
  const SparseMatrix& m_;
  const SparseMatrix& d_;
  const SparseMatrix& k_;
  Index n_;
  double sigma_ = 0.0;
  SparseMatrix d_plus_sigma_m_;
  Eigen::SparseLU<SparseMatrix, Eigen::COLAMDOrdering<int>> lu_;
};

}  // namespace

QuadraticEigenResult solve_quadratic_eigen_sparse(const SparseMatrix& mass,
                                                  const SparseMatrix& damping,
                                                  const SparseMatrix& stiffness,
                                                  const SparseEigenOptions& options) {
  const Index n2 = 2 * mass.rows();
  // NaN or inf (an overflowing speed times G) would be reported as a failed factorisation.
  const auto finite = [](const SparseMatrix& m) {
    for (Index j = 0; j < m.outerSize(); ++j)
      for (SparseMatrix::InnerIterator it(m, j); it; ++it)
        if (!std::isfinite(it.value())) return false;
    return true;
  };
  if (!finite(mass) || !finite(damping) || !finite(stiffness))
    throw ModelError(
        "the matrices M, C + ΩG, K hold non-finite numbers (inf or NaN): a speed or an input is "
        "too large for double precision");
  QuadraticShiftInvertOp op(mass, damping, stiffness);
  // Conjugate pairs, and the x/y pairs of an isotropic rotor at rest, give clusters of up to four
  // eigenvalues of equal magnitude; a cut through a cluster stalls Arnoldi. A stalled solve is
  // retried with the cut moved by one. The first cut is at a multiple of four, which falls between
  // clusters in the usual cases.
  const Index first = (options.count + 3) / 4 * 4;
  for (Index extra = 0; extra < 4; ++extra) {
    const Index nev = std::min(first + extra, n2 - 2);
    // An even ncv: with an odd one the restarts kept splitting conjugate pairs and stalled
    // (measured: 1000-DOF rod blocks 14 ms with ncv = 2 nev, no convergence with 2 nev + 1).
    const Index ncv = std::min(n2, (std::max<Index>(2 * nev, nev + 20) + 1) / 2 * 2);
    Spectra::GenEigsRealShiftSolver<QuadraticShiftInvertOp> solver(op, nev, ncv, options.shift);
    solver.init();
    solver.compute(Spectra::SortRule::LargestMagn, options.max_iterations, options.tolerance,
                   Spectra::SortRule::SmallestMagn);
    if (solver.info() != Spectra::CompInfo::Successful) continue;
    QuadraticEigenResult result;
    result.values = solver.eigenvalues();
    result.vectors = solver.eigenvectors().topRows(mass.rows());
    for (Index j = 0; j < result.vectors.cols(); ++j) {
      const double norm = result.vectors.col(j).norm();
      if (norm > 0) result.vectors.col(j) /= norm;
    }
    return result;
  }
  throw SolverError(fmt::format(
      "sparse eigen-solve did not converge for {} eigenvalues near the shift {} 1/s in {} "
      "iterations (four cuts tried)",
      options.count, options.shift, options.max_iterations));
}

UndampedModes solve_undamped_sparse(const SparseMatrix& mass, const SparseMatrix& stiffness,
                                    Index count) {
  using Op = Spectra::SymShiftInvert<double, Eigen::Sparse, Eigen::Sparse>;
  using BOp = Spectra::SparseSymMatProd<double>;
  Op op(stiffness, mass);
  BOp bop(mass);
  const Index n = mass.rows();
  const Index nev = std::min(count, n - 1);
  const Index ncv = std::min(n, std::max<Index>(2 * nev + 1, nev + 20));
  // σ < 0 makes K − σM positive definite even for a free rotor (K only semidefinite).
  Spectra::SymGEigsShiftSolver<Op, BOp, Spectra::GEigsMode::ShiftInvert> solver(op, bop, nev, ncv,
                                                                                -1.0);
  solver.init();
  solver.compute(Spectra::SortRule::LargestMagn, 1000, 1e-10, Spectra::SortRule::SmallestAlge);
  if (solver.info() != Spectra::CompInfo::Successful)
    throw SolverError("sparse undamped eigen-solve did not converge");
  return {solver.eigenvalues(), solver.eigenvectors()};
}

}  // namespace rubdyn
