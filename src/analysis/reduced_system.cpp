#include "rubdyn/analysis/reduced_system.hpp"

#include <fmt/format.h>
#include <Eigen/SparseLU>
#include <algorithm>
#include <cmath>

#include "rubdyn/core/error.hpp"
#include "rubdyn/solvers/dof_partition.hpp"
#include "rubdyn/solvers/quadratic_eigen.hpp"

namespace rubdyn {
namespace {

// A static correction of which the modes hold all but this fraction (M-norm) is left out.
constexpr double kStaticCorrectionFloor = 1e-6;

// Tᵀ X T, stored sparse for the integrator (it is dense: r is small).
SparseMatrix project(const SparseMatrix& x, const Matrix& t) {
  const Matrix xt = x * t;
  const Matrix reduced = t.transpose() * xt;
  return reduced.sparseView(0.0, 0.0);
}

}  // namespace

ReducedTransientSystem::ReducedTransientSystem(const RotorTransientSystem& full, int modes,
                                               const std::vector<Index>& kept)
    : full_(full), modes_(modes) {
  if (full.free_spool() != nullptr)
    throw ModelError(
        "modal reduction needs a prescribed speed: a free spin's torques need the whole state");
  const Index n = full.size();
  // B: the force elements' DOFs and the DOFs whose load changes in time.
  varying_ = full.varying_force_dofs();
  std::vector<Index> b = varying_;
  for (Index d : kept)
    if (d >= 0 && d < full.size()) b.push_back(d);
  for (const auto& e : full.forces())
    for (Index d : e->dofs())
      if (full.local_index(d) >= 0) b.push_back(full.local_index(d));
  std::sort(b.begin(), b.end());
  b.erase(std::unique(b.begin(), b.end()), b.end());
  boundary_ = b;
  std::vector<bool> on_boundary(static_cast<std::size_t>(n), false);
  for (Index d : b) on_boundary[static_cast<std::size_t>(d)] = true;
  std::vector<Index> interior;
  for (Index d = 0; d < n; ++d)
    if (!on_boundary[static_cast<std::size_t>(d)]) interior.push_back(d);
  const auto ni = static_cast<Index>(interior.size()), nb = static_cast<Index>(b.size());
  if (ni < 2)
    throw ModelError(fmt::format(
        "modal reduction: nothing to reduce: all but {} of the {} moving DOFs are kept physical "
        "(interactions, changing loads, supports)",
        ni, n));
  if (modes < 1 || modes >= ni)
    throw ModelError(fmt::format(
        "modal reduction: {} modes asked, but the interior (the DOFs not kept physical) has {} "
        "DOFs: give 1 to {}",
        modes, ni, ni - 1));

  const SparseMatrix k_ii = extract_block(full.stiffness(), interior, interior);
  const SparseMatrix k_ib = extract_block(full.stiffness(), interior, b);
  const SparseMatrix m_ii = extract_block(full.mass(), interior, interior);
  Eigen::SparseLU<SparseMatrix> lu;
  lu.compute(k_ii);
  if (lu.info() != Eigen::Success)
    throw ModelError(
        "modal reduction: the model is not held with the contact and loaded DOFs fixed (the "
        "interior stiffness is singular): add supports");
  // Constraint modes Ψ = −K_II⁻¹ K_IB and the static correction of the constant interior load.
  const Matrix psi = -lu.solve(Matrix(k_ib));
  Vector constant_interior(ni);
  for (Index i = 0; i < ni; ++i) constant_interior[i] = full.constant_force()[interior[i]];
  // Fixed-interface modes of the symmetric part (a bearing's cross-coupling makes K
  // unsymmetric; its part in the modes is small, and the reduced K keeps it whole).
  const SparseMatrix k_sym = 0.5 * (k_ii + SparseMatrix(k_ii.transpose()));
  const UndampedModes fixed = solve_undamped_sparse(m_ii, k_sym, modes);
  // The static correction is what the modes miss of the static response: made M-orthogonal to
  // them (the modes are M-orthonormal) and M-normalised, or left out if they hold all of it (a
  // static shape close to the first mode's would leave M_r singular).
  Vector static_shape;
  if (constant_interior.cwiseAbs().maxCoeff() > 0) {
    static_shape = lu.solve(constant_interior);
    const double before = std::sqrt(static_shape.dot(m_ii * static_shape));
    static_shape -= fixed.shapes * (fixed.shapes.transpose() * (m_ii * static_shape));
    const double after = std::sqrt(static_shape.dot(m_ii * static_shape));
    if (after > kStaticCorrectionFloor * before)
      static_shape /= after;
    else
      static_shape.resize(0);
  }
  const bool correction = static_shape.size() > 0;

  const Index extra = correction ? 1 : 0, r = modes + extra + nb;
  basis_ = Matrix::Zero(n, r);
  for (Index i = 0; i < ni; ++i) {
    basis_.row(interior[i]).head(modes) = fixed.shapes.row(i);
    if (correction) basis_(interior[i], modes) = static_shape[i];
    basis_.row(interior[i]).tail(nb) = psi.row(i);
  }
  position_.assign(static_cast<std::size_t>(n), -1);
  for (Index j = 0; j < nb; ++j) {
    basis_(b[j], modes + extra + j) = 1.0;
    position_[static_cast<std::size_t>(b[j])] = modes + extra + j;
  }
  mass_ = project(full.mass(), basis_);
  damping_ = project(full.damping(), basis_);
  gyroscopic_ = project(full.varying_damping(), basis_);
  stiffness_ = project(full.stiffness(), basis_);
  spin_acceleration_ = project(full.varying_stiffness(), basis_);
  constant_projected_ = basis_.transpose() * full.constant_force();
  full_q_ = Vector::Zero(n);
  full_v_ = Vector::Zero(n);
  full_f_ = Vector::Zero(n);
}

void ReducedTransientSystem::external_force(double t, Vector& force) const {
  // Tᵀ f = Tᵀ f_constant + the changing part, which lies on B where T is the identity.
  force = constant_projected_;
  for (Index d : varying_) full_f_[d] = 0.0;
  full_.add_varying_force(full_.kinematics(t), full_f_);
  for (Index d : varying_) {
    force[position_[static_cast<std::size_t>(d)]] += full_f_[d];
    full_f_[d] = 0.0;
  }
}

bool ReducedTransientSystem::add_nonlinear_force(double t, const Vector& z, const Vector& zdot,
                                                 Vector& force, NonlinearTangent* tangent) const {
  for (Index d : boundary_) {
    const Index p = position_[static_cast<std::size_t>(d)];
    full_q_[d] = z[p];
    full_v_[d] = zdot[p];
    full_f_[d] = 0.0;
  }
  NonlinearTangent* const full_tangent = tangent ? &tangent_ : nullptr;
  if (full_tangent) full_tangent->clear();
  const bool any = full_.add_nonlinear_force(t, full_q_, full_v_, full_f_, full_tangent);
  for (Index d : boundary_) {
    force[position_[static_cast<std::size_t>(d)]] += full_f_[d];
    full_f_[d] = 0.0;
  }
  if (tangent) {
    const auto map = [this](const std::vector<Eigen::Triplet<double>>& from,
                            std::vector<Eigen::Triplet<double>>& to) {
      for (const auto& e : from)
        to.emplace_back(position_[static_cast<std::size_t>(e.row())],
                        position_[static_cast<std::size_t>(e.col())], e.value());
    };
    map(tangent_.d_q, tangent->d_q);
    map(tangent_.d_qdot, tangent->d_qdot);
  }
  return any;
}

std::vector<std::pair<Index, Index>> ReducedTransientSystem::nonlinear_pattern() const {
  std::vector<std::pair<Index, Index>> pattern;
  for (auto [i, j] : full_.nonlinear_pattern())
    pattern.emplace_back(position_[static_cast<std::size_t>(i)],
                         position_[static_cast<std::size_t>(j)]);
  return pattern;
}

void ReducedTransientSystem::expand_rows(const Vector& z, const std::vector<Index>& rows,
                                         Vector& out) const {
  for (Index d : rows) {
    const Index p = position_[static_cast<std::size_t>(d)];
    out[d] = p >= 0 ? z[p] : basis_.row(d).dot(z);
  }
}

}  // namespace rubdyn
