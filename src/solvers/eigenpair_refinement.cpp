#include <Eigen/SparseLU>
#include <cmath>

#include "rubdyn/solvers/quadratic_eigen.hpp"

namespace rubdyn {

std::optional<EigenPair> refine_quadratic_eigenpair(const SparseMatrix& mass,
                                                    const SparseMatrix& damping,
                                                    const SparseMatrix& stiffness, Complex guess,
                                                    const ComplexVector& guess_vector,
                                                    int max_iterations) {
  using ComplexSparse = Eigen::SparseMatrix<Complex>;
  const ComplexSparse m = mass.cast<Complex>(), d = damping.cast<Complex>(),
                      k = stiffness.cast<Complex>();
  const ComplexVector v = guess_vector / guess_vector.norm();
  ComplexVector q = v / v.dot(v);  // vᴴq = 1 (dot conjugates its first argument)
  Complex lambda = guess;
  Eigen::SparseLU<ComplexSparse, Eigen::COLAMDOrdering<int>> lu;
  bool analysed = false;
  for (int it = 0; it < max_iterations; ++it) {
    const ComplexSparse p = (lambda * lambda) * m + lambda * d + k;
    if (!analysed) {
      lu.analyzePattern(p);  // the pattern is the same at every λ
      analysed = true;
    }
    lu.factorize(p);
    if (lu.info() != Eigen::Success) {
      // λ is an eigenvalue to working precision: P is singular and q its null vector.
      return EigenPair{lambda, q / q.norm()};
    }
    const ComplexVector u = lu.solve((2.0 * lambda) * (m * q) + d * q);
    const Complex vu = v.dot(u);
    if (!std::isfinite(std::abs(vu)) || std::abs(vu) == 0.0) return std::nullopt;
    const Complex step = 1.0 / vu;
    lambda -= step;
    q = u / vu;
    if (std::abs(step) <= 1e-12 * std::abs(lambda)) return EigenPair{lambda, q / q.norm()};
  }
  return std::nullopt;
}

}  // namespace rubdyn
