#include "rubdyn/analysis/guyan_reduction.hpp"

#include <fmt/format.h>
#include <Eigen/SparseLU>
#include <algorithm>

#include "rubdyn/core/error.hpp"
#include "rubdyn/solvers/dof_partition.hpp"

namespace rubdyn {

GuyanReduction guyan_reduce(const RotorModel& model, const LinearRotorSystem& system,
                            const std::vector<Index>& boundary, double speed) {
  GuyanReduction out;
  out.nodes = boundary;
  const std::vector<Index> eliminated = system.eliminated_dofs();
  const auto is_eliminated = [&](Index d) {
    return std::binary_search(eliminated.begin(), eliminated.end(), d);
  };
  std::vector<bool> on_boundary(static_cast<std::size_t>(system.size()), false);
  for (Index n : boundary) {
    const int id = model.nodes().at(static_cast<std::size_t>(n)).id;
    for (int d = 0; d < kDofsPerNode; ++d) {
      const Index dof = global_dof(n, static_cast<Dof>(d));
      if (on_boundary[static_cast<std::size_t>(dof)])
        throw ModelError(fmt::format("boundary node {} is given twice", id));
      if (std::binary_search(model.dependent_dofs().begin(), model.dependent_dofs().end(), dof))
        throw ModelError(fmt::format(
            "boundary node {} follows a rigid link: give the link's independent node", id));
      if (is_eliminated(dof)) continue;
      on_boundary[static_cast<std::size_t>(dof)] = true;
      out.dofs.push_back(dof);
    }
  }
  std::vector<Index> interior;
  for (Index d = 0; d < system.size(); ++d)
    if (!on_boundary[static_cast<std::size_t>(d)] && !is_eliminated(d)) interior.push_back(d);

  SparseMatrix damping = system.damping_at(speed);
  if (speed != 0) damping += speed * system.gyroscopic;
  const SparseMatrix k = system.stiffness_at(speed);
  // T's interior rows: −K_II⁻¹ K_IB.
  Matrix psi(static_cast<Index>(interior.size()), static_cast<Index>(out.dofs.size()));
  if (!interior.empty()) {
    const SparseMatrix kii = extract_block(k, interior, interior);
    Eigen::SparseLU<SparseMatrix> lu;
    lu.compute(kii);
    if (lu.info() != Eigen::Success)
      throw ModelError(
          "the interior is not held: a part of the model that no boundary DOF reaches moves "
          "freely (K_II is singular); add its nodes to the boundary or restrain it");
    psi = -lu.solve(Matrix(extract_block(k, interior, out.dofs)));
    if (!psi.allFinite()) throw ModelError("the interior is not held (K_II is singular)");
  }
  // T = [I; Ψ] in (B, I) order; Tᵀ X T for each matrix.
  const auto reduce = [&](const SparseMatrix& x) {
    Matrix r = Matrix(extract_block(x, out.dofs, out.dofs));
    if (interior.empty()) return r;
    // Sparse times dense throughout: the interior is never held dense.
    const Matrix xii_psi = extract_block(x, interior, interior) * psi;
    r += extract_block(x, out.dofs, interior) * psi;
    r += psi.transpose() * Matrix(extract_block(x, interior, out.dofs));
    r += psi.transpose() * xii_psi;
    // A symmetric matrix (to round-off) reduces to a symmetric one: kept so.
    const SparseMatrix skew = x - SparseMatrix(x.transpose());
    if (skew.norm() <= 1e-13 * x.norm()) r = (0.5 * (r + r.transpose())).eval();
    return r;
  };
  out.stiffness = reduce(k);
  out.mass = reduce(system.mass);
  out.damping = reduce(damping);
  return out;
}

}  // namespace rubdyn
