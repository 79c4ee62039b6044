// Eigenvalues λ and right eigenvectors q of the quadratic problem (λ² M + λ D + K) q = 0, solved
// in first-order (state-space) form. D may be non-symmetric (it holds Ω G); M must be positive
// definite. Dense: all 2n eigenpairs. Sparse: the `count` eigenvalues nearest a real shift, by
// Spectra's shift-and-invert Arnoldi with one sparse LU of K + σD + σ²M.
#pragma once

#include <optional>

#include "rubdyn/core/types.hpp"

namespace rubdyn {

struct QuadraticEigenResult {
  ComplexVector values;   ///< λ (1/s)
  ComplexMatrix vectors;  ///< columns: q part of each eigenvector (unit 2-norm)
};

QuadraticEigenResult solve_quadratic_eigen_dense(const Matrix& mass, const Matrix& damping,
                                                 const Matrix& stiffness);

struct SparseEigenOptions {
  Index count = 20;     ///< eigenvalues wanted (conjugates count separately)
  double shift = -1.0;  ///< σ (1/s); slightly negative so that free rotors (K singular) work
  /// Spectra's relative residual tolerance. The operator is not symmetric, so eigenvalue errors are
  /// first order in the residual: about 1e-8 relative at worst (much less in practice, where the
  /// Ritz values converge ahead of the vectors); tighter stalls on round-off in the LU solves of
  /// stiff rotors.
  double tolerance = 1e-8;
  /// Restarts per attempt. The lateral block of a finely meshed overhung rotor (the reference
  /// rotor in 40 elements) needs a few hundred; a converged solve stops at once, so the bound
  /// costs nothing where it is not needed.
  Index max_iterations = 1000;
};

QuadraticEigenResult solve_quadratic_eigen_sparse(const SparseMatrix& mass,
                                                  const SparseMatrix& damping,
                                                  const SparseMatrix& stiffness,
                                                  const SparseEigenOptions& options);

/// One eigenpair of (λ²M + λD + K) q = 0 refined from a nearby guess by nonlinear inverse
/// iteration (Ruhe 1973): u = P(λ)⁻¹ P'(λ) q, λ ← λ − 1/(vᴴu), q ← u/(vᴴu), v = the guess.
/// Quadratic convergence to a simple eigenvalue; std::nullopt if |Δλ| ≤ 1e-12 |λ| is not
/// reached in `max_iterations`. Sparse complex LU of P(λ) each step.
struct EigenPair {
  Complex value;
  ComplexVector vector;  ///< unit 2-norm
};
std::optional<EigenPair> refine_quadratic_eigenpair(const SparseMatrix& mass,
                                                    const SparseMatrix& damping,
                                                    const SparseMatrix& stiffness, Complex guess,
                                                    const ComplexVector& guess_vector,
                                                    int max_iterations = 12);

/// Lowest undamped modes: K φ = ω² M φ with M-normalised φ, ω² ascending.
struct UndampedModes {
  Vector omega_squared;  ///< ω² (1/s²); tiny negative values from round-off are kept as computed
  Matrix shapes;         ///< columns φ with φᵀ M φ = 1
};

UndampedModes solve_undamped_dense(const Matrix& mass, const Matrix& stiffness);
UndampedModes solve_undamped_sparse(const SparseMatrix& mass, const SparseMatrix& stiffness,
                                    Index count);

}  // namespace rubdyn
