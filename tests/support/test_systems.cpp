#include "support/test_systems.hpp"

namespace rubdyn::test {

MatrixSystem::MatrixSystem(Matrix m, Matrix c, Matrix k, std::function<void(double, Vector&)> force,
                           double k3)
    : m_(m.sparseView()),
      c_(c.sparseView()),
      k_(k.sparseView()),
      c1_(m.rows(), m.cols()),
      k1_(m.rows(), m.cols()),
      force_(std::move(force)),
      k3_(k3) {}

void MatrixSystem::vary(const Matrix& c1, std::function<double(double)> c_scale, const Matrix& k1,
                        std::function<double(double)> k_scale) {
  c1_ = c1.sparseView();
  k1_ = k1.sparseView();
  c_scale_ = std::move(c_scale);
  k_scale_ = std::move(k_scale);
}

void MatrixSystem::external_force(double t, Vector& f) const {
  f.setZero(size());
  if (force_) force_(t, f);
}

bool MatrixSystem::add_nonlinear_force(double, const Vector& q, const Vector&, Vector& f,
                                       NonlinearTangent* tangent) const {
  if (k3_ == 0.0) return false;
  for (Index i = 0; i < size(); ++i) {
    f[i] -= k3_ * q[i] * q[i] * q[i];
    if (tangent) tangent->d_q.emplace_back(i, i, -3.0 * k3_ * q[i] * q[i]);
  }
  return true;
}

std::vector<std::pair<Index, Index>> MatrixSystem::nonlinear_pattern() const {
  std::vector<std::pair<Index, Index>> p;
  for (Index i = 0; i < size(); ++i) p.emplace_back(i, i);
  return p;
}

ElementOnPointMass::ElementOnPointMass(double m, const ForceElement& element, double k,
                                       std::function<void(double, Vector&)> force)
    : element_(element),
      mass_(Matrix(m * Matrix::Identity(2, 2)).sparseView()),
      stiffness_(Matrix(k * Matrix::Identity(2, 2)).sparseView()),
      zero_(2, 2),
      force_(std::move(force)) {}

void ElementOnPointMass::external_force(double t, Vector& f) const {
  f.setZero(2);
  if (force_) force_(t, f);
}

ForceContribution ElementOnPointMass::evaluate(double t, const Vector& q, const Vector& v) const {
  ForceContribution c;
  element_.evaluate({t, 0, 0, 0}, q, v, c);
  return c;
}

bool ElementOnPointMass::add_nonlinear_force(double t, const Vector& q, const Vector& v, Vector& f,
                                             NonlinearTangent* tangent) const {
  const ForceContribution c = evaluate(t, q, v);
  f += c.force.head(2);
  if (tangent)
    for (Index i = 0; i < 2; ++i)
      for (Index j = 0; j < 2; ++j) {
        tangent->d_q.emplace_back(i, j, c.d_force_d_q(i, j));
        tangent->d_qdot.emplace_back(i, j, c.d_force_d_qdot(i, j));
      }
  return c.active;
}

}  // namespace rubdyn::test
