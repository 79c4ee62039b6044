#include "rubdyn/analysis/guyan_reduction.hpp"

#include <fmt/format.h>
#include <Eigen/SparseLU>
#include <algorithm>

#include "rubdyn/core/error.hpp"
#include "rubdyn/elements/matrix_element.hpp"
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
        throw ModelError(
            fmt::format("boundary node {} follows a rigid link or constraint ({}): "
                        "keep the DOFs it follows instead",
                        id, model.describe_dof(dof)));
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

RotorModel condensed_model(const RotorModel& model, const std::vector<Index>& kept,
                           const std::string& name) {
  for (const auto& e : model.elements())
    if (e->spins())
      throw ModelError(
          fmt::format("a {} element spins: a condensed model would lose its "
                      "gyroscopic terms",
                      e->kind()));
  // Rigid links and constraints are in the system's matrices (Pᵀ K P): their dependent DOFs may
  // be condensed out with the interior, never kept (guyan_reduce refuses a boundary node that
  // has one), so the condensed model needs none of its own.
  const GuyanReduction r = guyan_reduce(model, build_linear_system(model), kept);
  // The reduced matrices on the kept nodes' 6 DOFs each (zero on their fixed DOFs).
  std::vector<Index> position(static_cast<std::size_t>(model.dof_count()), -1);
  std::vector<Node> nodes;
  for (std::size_t i = 0; i < kept.size(); ++i) {
    nodes.push_back(model.nodes().at(static_cast<std::size_t>(kept[i])));
    for (int d = 0; d < kDofsPerNode; ++d)
      position[static_cast<std::size_t>(global_dof(kept[i], static_cast<Dof>(d)))] =
          global_dof(static_cast<Index>(i), static_cast<Dof>(d));
  }
  const Index n = static_cast<Index>(kept.size()) * kDofsPerNode;
  const auto scatter = [&](const Matrix& m) {
    Matrix out = Matrix::Zero(n, n);
    for (std::size_t i = 0; i < r.dofs.size(); ++i)
      for (std::size_t j = 0; j < r.dofs.size(); ++j)
        out(position[static_cast<std::size_t>(r.dofs[i])],
            position[static_cast<std::size_t>(r.dofs[j])]) =
            m(static_cast<Index>(i), static_cast<Index>(j));
    return out;
  };
  std::vector<Index> local(kept.size());
  for (std::size_t i = 0; i < kept.size(); ++i) local[i] = static_cast<Index>(i);
  std::vector<Index> fixed;
  for (Index d : model.fixed_dofs())
    if (position[static_cast<std::size_t>(d)] >= 0)
      fixed.push_back(position[static_cast<std::size_t>(d)]);
  std::sort(fixed.begin(), fixed.end());
  std::vector<std::shared_ptr<const Element>> elements = {std::make_shared<MatrixElement>(
      name, local, scatter(r.stiffness), scatter(r.mass), scatter(r.damping))};
  return RotorModel(model.name(), model.units(), std::move(nodes), std::move(elements), NoDamping{},
                    {}, std::move(fixed), {}, model.rotor_axis());
}

}  // namespace rubdyn
