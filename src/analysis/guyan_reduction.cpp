#include "rubdyn/analysis/guyan_reduction.hpp"

#include <fmt/format.h>
#include <Eigen/SparseLU>
#include <algorithm>
#include <cmath>
#include <set>

#include "rubdyn/core/error.hpp"
#include "rubdyn/elements/matrix_element.hpp"
#include "rubdyn/elements/spin_inertia.hpp"
#include "rubdyn/solvers/dof_partition.hpp"

namespace rubdyn {

GuyanReduction guyan_reduce(const RotorModel& model, const LinearRotorSystem& system,
                            const std::vector<Index>& boundary, double speed) {
  const std::vector<Index> eliminated = system.eliminated_dofs();
  std::vector<Index> dofs;
  std::vector<bool> listed(model.nodes().size(), false);
  for (Index n : boundary) {
    const int id = model.nodes().at(static_cast<std::size_t>(n)).id;
    if (listed[static_cast<std::size_t>(n)])
      throw ModelError(fmt::format("boundary node {} is given twice", id));
    listed[static_cast<std::size_t>(n)] = true;
    for (int d = 0; d < kDofsPerNode; ++d) {
      const Index dof = global_dof(n, static_cast<Dof>(d));
      if (std::binary_search(model.dependent_dofs().begin(), model.dependent_dofs().end(), dof))
        throw ModelError(
            fmt::format("boundary node {} follows a rigid link or constraint ({}): "
                        "keep the DOFs it follows instead",
                        id, model.describe_dof(dof)));
      if (!std::binary_search(eliminated.begin(), eliminated.end(), dof)) dofs.push_back(dof);
    }
  }
  GuyanReduction out = guyan_reduce_dofs(model, system, dofs, speed);
  out.nodes = boundary;
  return out;
}

GuyanReduction guyan_reduce_dofs(const RotorModel& model, const LinearRotorSystem& system,
                                 const std::vector<Index>& boundary, double speed) {
  GuyanReduction out;
  const std::vector<Index> eliminated = system.eliminated_dofs();
  std::vector<bool> on_boundary(static_cast<std::size_t>(system.size()), false);
  for (Index dof : boundary) {
    if (dof < 0 || dof >= system.size())
      throw ModelError(fmt::format("boundary DOF {} is outside the model", dof));
    if (on_boundary[static_cast<std::size_t>(dof)])
      throw ModelError(fmt::format("boundary DOF {} is given twice", model.describe_dof(dof)));
    if (std::binary_search(eliminated.begin(), eliminated.end(), dof))
      throw ModelError(fmt::format(
          "{} is fixed or follows a rigid link or constraint: it cannot be a boundary DOF",
          model.describe_dof(dof)));
    on_boundary[static_cast<std::size_t>(dof)] = true;
  }
  out.dofs = boundary;
  for (Index d = 0; d < system.size(); ++d)
    if (!on_boundary[static_cast<std::size_t>(d)] &&
        !std::binary_search(eliminated.begin(), eliminated.end(), d))
      out.interior.push_back(d);
  const std::vector<Index>& interior = out.interior;

  SparseMatrix damping = system.damping_at(speed);
  if (speed != 0) damping += speed * system.gyroscopic;
  const SparseMatrix k = system.stiffness_at(speed);
  // T's interior rows: Ψ = −K_II⁻¹ K_IB.
  Matrix& psi = out.recovery;
  psi.resize(static_cast<Index>(interior.size()), static_cast<Index>(out.dofs.size()));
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
  // A spin inertia (a deck rotor's grid) carries over onto its node, whose tilts (rx, ry) must
  // stay in the a-set: its gyroscopic terms act there, and the reduction at rest does not see
  // them. Other spinning elements (shafts, disks) would lose theirs.
  const std::set<Index> keeps_dof(kept.begin(), kept.end());
  std::vector<const SpinInertia*> spinning;
  for (const auto& e : model.elements()) {
    if (!e->spins()) continue;
    const auto* s = dynamic_cast<const SpinInertia*>(e.get());
    if (s == nullptr)
      throw ModelError(
          fmt::format("a {} element spins: a condensed model keeps a rotor only as its nodes' spin "
                      "inertias (a deck's ROTORG rotor), and would lose its gyroscopic terms",
                      e->kind()));
    for (Dof d : {Dof::Rx, Dof::Ry}) {
      const Index dof = global_dof(s->nodes()[0], d);
      if (model.is_fixed(dof) || keeps_dof.count(dof)) continue;
      if (std::binary_search(model.dependent_dofs().begin(), model.dependent_dofs().end(), dof))
        throw ModelError(
            fmt::format("{} spins (a rotor's) but follows a rigid link or "
                        "constraint: a condensed model cannot keep its gyroscopic "
                        "terms there",
                        model.describe_dof(dof)));
      throw ModelError(
          fmt::format("{} spins (a rotor's): keep it in the a-set, where its "
                      "gyroscopic terms act",
                      model.describe_dof(dof)));
    }
    spinning.push_back(s);
  }
  // Rigid links and constraints are in the system's matrices (Pᵀ K P); their dependent DOFs on
  // the kept nodes are recovered below.
  const GuyanReduction r = guyan_reduce_dofs(model, build_linear_system(model), kept);
  // The kept nodes, in the model's order, and each of their DOFs' new index: a node is left out
  // only when the condensation takes some of its DOFs and keeps none.
  std::vector<bool> keeps(model.nodes().size(), true);
  for (Index d : r.interior) keeps[static_cast<std::size_t>(d / kDofsPerNode)] = false;
  for (Index d : kept) keeps[static_cast<std::size_t>(d / kDofsPerNode)] = true;
  std::vector<Index> position(static_cast<std::size_t>(model.dof_count()), -1);
  std::vector<Node> nodes;
  for (std::size_t i = 0; i < keeps.size(); ++i) {
    if (!keeps[i]) continue;
    const auto at = static_cast<Index>(nodes.size());
    nodes.push_back(model.nodes()[i]);
    for (int d = 0; d < kDofsPerNode; ++d)
      position[static_cast<std::size_t>(global_dof(static_cast<Index>(i), static_cast<Dof>(d)))] =
          global_dof(at, static_cast<Dof>(d));
  }
  const Index n = static_cast<Index>(nodes.size()) * kDofsPerNode;
  const auto scatter = [&](const Matrix& m) {
    Matrix out = Matrix::Zero(n, n);
    for (std::size_t i = 0; i < r.dofs.size(); ++i)
      for (std::size_t j = 0; j < r.dofs.size(); ++j)
        out(position[static_cast<std::size_t>(r.dofs[i])],
            position[static_cast<std::size_t>(r.dofs[j])]) =
            m(static_cast<Index>(i), static_cast<Index>(j));
    return out;
  };
  std::vector<Index> local(nodes.size());
  for (std::size_t i = 0; i < nodes.size(); ++i) local[i] = static_cast<Index>(i);
  std::vector<Index> fixed;
  for (Index d : model.fixed_dofs())
    if (position[static_cast<std::size_t>(d)] >= 0)
      fixed.push_back(position[static_cast<std::size_t>(d)]);
  std::sort(fixed.begin(), fixed.end());

  // Each other DOF of a kept node as a row on the kept DOFs: an interior one's Ψ row; a
  // dependent one's P row, its independent DOFs each kept (itself), interior (Ψ) or fixed (0).
  std::vector<Index> interior_row(static_cast<std::size_t>(model.dof_count()), -1);
  for (std::size_t i = 0; i < r.interior.size(); ++i)
    interior_row[static_cast<std::size_t>(r.interior[i])] = static_cast<Index>(i);
  std::vector<Index> kept_column(static_cast<std::size_t>(model.dof_count()), -1);
  for (std::size_t j = 0; j < r.dofs.size(); ++j)
    kept_column[static_cast<std::size_t>(r.dofs[j])] = static_cast<Index>(j);
  const auto add_row = [&](Index dof, double factor, Vector& row) {
    if (const Index j = kept_column[static_cast<std::size_t>(dof)]; j >= 0)
      row[j] += factor;
    else if (const Index i = interior_row[static_cast<std::size_t>(dof)]; i >= 0)
      row += factor * r.recovery.row(i).transpose();
  };
  const SparseMatrix p = model.constraint_map();
  const SparseMatrix p_rows = p.size() > 0 ? SparseMatrix(p.transpose()) : SparseMatrix();
  std::vector<LinearConstraint> constraints;
  for (Index dof = 0; dof < model.dof_count(); ++dof) {
    if (position[static_cast<std::size_t>(dof)] < 0 ||
        kept_column[static_cast<std::size_t>(dof)] >= 0 || model.is_fixed(dof))
      continue;
    Vector row = Vector::Zero(static_cast<Index>(r.dofs.size()));
    if (std::binary_search(model.dependent_dofs().begin(), model.dependent_dofs().end(), dof)) {
      for (SparseMatrix::InnerIterator it(p_rows, dof); it; ++it)
        add_row(it.row(), it.value(), row);
    } else {
      add_row(dof, 1.0, row);
    }
    LinearConstraint c{name + " recovery", position[static_cast<std::size_t>(dof)], {}};
    const double scale = row.size() > 0 ? row.cwiseAbs().maxCoeff() : 0.0;
    for (Index j = 0; j < row.size(); ++j)
      if (std::abs(row[j]) > 1e-14 * scale)
        c.terms.emplace_back(
            position[static_cast<std::size_t>(r.dofs[static_cast<std::size_t>(j)])], row[j]);
    constraints.push_back(std::move(c));
  }
  std::vector<std::shared_ptr<const Element>> elements = {std::make_shared<MatrixElement>(
      name, local, scatter(r.stiffness), scatter(r.mass), scatter(r.damping))};
  for (const SpinInertia* s : spinning)
    elements.push_back(std::make_shared<SpinInertia>(
        position[static_cast<std::size_t>(global_dof(s->nodes()[0], Dof::Ux))] / kDofsPerNode,
        s->polar_inertia()));
  // The spools on the kept nodes (a spool whose nodes are all condensed out is left out).
  std::vector<Spool> spools;
  for (const Spool& s : model.spools()) {
    Spool kept_spool{s.name, s.speed_ratio, {}};
    for (Index n : s.nodes)
      if (const Index at = position[static_cast<std::size_t>(global_dof(n, Dof::Ux))]; at >= 0)
        kept_spool.nodes.push_back(at / kDofsPerNode);
    if (!kept_spool.nodes.empty()) spools.push_back(std::move(kept_spool));
  }
  return RotorModel(model.name(), model.units(), std::move(nodes), std::move(elements), NoDamping{},
                    std::move(spools), std::move(fixed), {}, model.rotor_frame(),
                    std::move(constraints));
}

}  // namespace rubdyn
