// Small SecondOrderSystems with known solutions, for integrator tests.
#pragma once

#include <functional>

#include "rubdyn/interaction/force_element.hpp"
#include "rubdyn/solvers/second_order_system.hpp"

namespace rubdyn::test {

/// M q̈ + C q̇ + K q = f(t) + g(q), constant matrices, optional Duffing term g_i = −k₃ q_i³;
/// with `vary`, C = C₀ + c(t) C₁ and K = K₀ + k(t) K₁ (a rotor's Ω G and Ω̇ Kst).
class MatrixSystem final : public SecondOrderSystem {
 public:
  MatrixSystem(Matrix m, Matrix c, Matrix k, std::function<void(double, Vector&)> force = {},
               double k3 = 0.0);
  void vary(const Matrix& c1, std::function<double(double)> c_scale, const Matrix& k1,
            std::function<double(double)> k_scale);
  Index size() const override { return m_.rows(); }
  const SparseMatrix& mass() const override { return m_; }
  const SparseMatrix& damping() const override { return c_; }
  const SparseMatrix& varying_damping() const override { return c1_; }
  const SparseMatrix& stiffness() const override { return k_; }
  const SparseMatrix& varying_stiffness() const override { return k1_; }
  double damping_scale(double t) const override { return c_scale_ ? c_scale_(t) : 0.0; }
  double stiffness_scale(double t) const override { return k_scale_ ? k_scale_(t) : 0.0; }
  void external_force(double t, Vector& f) const override;
  bool add_nonlinear_force(double t, const Vector& q, const Vector& qdot, Vector& f,
                           NonlinearTangent* tangent) const override;
  bool nonlinear() const override { return k3_ != 0.0; }
  std::vector<std::pair<Index, Index>> nonlinear_pattern() const override;
  std::vector<double> breakpoints() const override { return {}; }

 private:
  SparseMatrix m_, c_, k_, c1_, k1_;
  std::function<void(double, Vector&)> force_;
  std::function<double(double)> c_scale_, k_scale_;
  double k3_;
};

/// A point mass m in the plane on an isotropic spring k, with a load f(t), and one force element
/// whose first two DOFs are the mass's (x, y): m q̈ + k q = f(t) + g(q, q̇). No spin (Ω = 0).
class ElementOnPointMass final : public SecondOrderSystem {
 public:
  ElementOnPointMass(double m, const ForceElement& element, double k = 0,
                     std::function<void(double, Vector&)> force = {});
  Index size() const override { return 2; }
  const SparseMatrix& mass() const override { return mass_; }
  const SparseMatrix& damping() const override { return zero_; }
  const SparseMatrix& varying_damping() const override { return zero_; }
  const SparseMatrix& stiffness() const override { return stiffness_; }
  const SparseMatrix& varying_stiffness() const override { return zero_; }
  double damping_scale(double) const override { return 0; }
  double stiffness_scale(double) const override { return 0; }
  void external_force(double t, Vector& f) const override;
  bool add_nonlinear_force(double t, const Vector& q, const Vector& v, Vector& f,
                           NonlinearTangent* tangent) const override;
  bool nonlinear() const override { return true; }
  std::vector<std::pair<Index, Index>> nonlinear_pattern() const override {
    return {{0, 0}, {0, 1}, {1, 0}, {1, 1}};
  }
  std::vector<double> breakpoints() const override { return {}; }
  /// The element's contribution at a state.
  ForceContribution evaluate(double t, const Vector& q, const Vector& v) const;

 private:
  const ForceElement& element_;
  SparseMatrix mass_, stiffness_, zero_;
  std::function<void(double, Vector&)> force_;
};

}  // namespace rubdyn::test
