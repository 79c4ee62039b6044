#include "rubdyn/model/assembly.hpp"

#include <fmt/format.h>
#include <algorithm>
#include <cmath>
#include <vector>

#include "rubdyn/core/error.hpp"

namespace rubdyn {
namespace {

// An element matrix whose largest entry (or a non-finite one) double precision cannot carry.
[[noreturn]] void fail_matrix(const Element& element, const std::vector<Node>& nodes,
                              const char* which, bool finite, double largest) {
  std::string ids;
  for (const Index n : element.nodes())
    ids += fmt::format("{}{}", ids.empty() ? "" : ", ", nodes[static_cast<std::size_t>(n)].id);
  throw ModelError(fmt::format(
      "the {} matrix of the {} element at node(s) {} {}: an input (a material constant, a "
      "dimension, a node's z, a mass, a coefficient or a spool's speed ratio) is too large or too "
      "small for double precision",
      which, element.kind(), ids,
      finite ? fmt::format("has an entry of {:.3g}, beyond ±{:g}", largest, kMatrixEntryLimit)
             : std::string("is not finite (inf or NaN)")));
}

void check_matrix(const Element& element, const std::vector<Node>& nodes, const Matrix& m,
                  const char* which) {
  const bool finite = m.allFinite();
  const double largest = finite ? m.cwiseAbs().maxCoeff() : 0.0;
  if (finite && largest <= kMatrixEntryLimit) return;
  fail_matrix(element, nodes, which, finite, largest);
}

using Triplets = std::vector<Eigen::Triplet<double>>;

void scatter(const Element& element, const Matrix& local, Triplets& out) {
  const auto& nodes = element.nodes();
  const Index n = local.rows();
  for (Index i = 0; i < n; ++i) {
    const Index gi = nodes[i / kDofsPerNode] * kDofsPerNode + i % kDofsPerNode;
    for (Index j = 0; j < n; ++j) {
      if (local(i, j) == 0.0) continue;
      const Index gj = nodes[j / kDofsPerNode] * kDofsPerNode + j % kDofsPerNode;
      out.emplace_back(gi, gj, local(i, j));
    }
  }
}

// A sparse local matrix, scaled by `factor`, into the model's DOFs.
void scatter(const Element& element, const SparseMatrix& local, double factor, Triplets& out) {
  const auto& nodes = element.nodes();
  for (Index col = 0; col < local.outerSize(); ++col) {
    const Index gj = nodes[col / kDofsPerNode] * kDofsPerNode + col % kDofsPerNode;
    for (SparseMatrix::InnerIterator it(local, col); it; ++it) {
      if (it.value() == 0.0) continue;
      const Index gi = nodes[it.row() / kDofsPerNode] * kDofsPerNode + it.row() % kDofsPerNode;
      out.emplace_back(gi, gj, factor * it.value());
    }
  }
}

// The checks of check_matrix on a sparse matrix's entries.
void check_matrix(const Element& element, const std::vector<Node>& nodes, const SparseMatrix& m,
                  double factor, const char* which) {
  double largest = 0.0;
  bool finite = true;
  for (Index k = 0; k < m.nonZeros(); ++k) {
    const double v = factor * m.valuePtr()[k];
    finite = finite && std::isfinite(v);
    largest = std::max(largest, std::abs(v));
  }
  if (finite && largest <= kMatrixEntryLimit) return;
  fail_matrix(element, nodes, which, finite, largest);
}

SparseMatrix to_sparse(Index n, const Triplets& triplets) {
  SparseMatrix m(n, n);
  m.setFromTriplets(triplets.begin(), triplets.end());
  m.makeCompressed();
  return m;
}

}  // namespace

SparseMatrix assemble_element_matrix(Index dof_count, const Element& element, const Matrix& local) {
  Triplets entries;
  scatter(element, local, entries);
  return to_sparse(dof_count, entries);
}

SparseMatrix assemble_element_matrix(Index dof_count, const Element& element,
                                     const SparseMatrix& local) {
  Triplets entries;
  scatter(element, local, 1.0, entries);
  return to_sparse(dof_count, entries);
}

void check_element_matrices(const Element& element, const std::vector<Node>& nodes) {
  if (element.sparse_matrix(MatrixKind::Mass)) {
    const std::pair<MatrixKind, const char*> kinds[] = {
        {MatrixKind::Mass, "mass"},
        {MatrixKind::Stiffness, "stiffness"},
        {MatrixKind::Damping, "damping"},
        {MatrixKind::Gyroscopic, "gyroscopic"},
        {MatrixKind::SpinAcceleration, "spin acceleration"}};
    for (const auto& [kind, which] : kinds)
      check_matrix(element, nodes, *element.sparse_matrix(kind), 1.0, which);
    return;
  }
  check_matrix(element, nodes, element.mass(), "mass");
  check_matrix(element, nodes, element.stiffness(), "stiffness");
  check_matrix(element, nodes, element.damping(), "damping");
  check_matrix(element, nodes, element.gyroscopic(), "gyroscopic");
  check_matrix(element, nodes, element.spin_acceleration_stiffness(), "spin acceleration");
}

AssembledMatrices assemble(const RotorModel& model) {
  const Index n = model.dof_count();
  // One matrix at a time, so that a single list of entries is held (a shaft of 10⁶ elements has
  // 4·10⁷ entries a matrix), reserved at its upper bound so that it never grows by copies.
  Triplets entries;
  // The gyroscopic terms of a spinning element turn with its spool: Ω_spool G = (r Ω) G, so they
  // enter at r times the reference speed's matrix (0 for an element that does not turn).
  enum class Scale { None, StructuralOnly, SpoolSpeed, LossFactor };
  const auto matrix = [&](const char* which, MatrixKind kind, auto local,
                          Scale scale = Scale::None) {
    const auto& elements = model.elements();
    std::size_t bound = 0;
    for (const auto& element : elements) {
      const auto dofs = static_cast<std::size_t>(element->local_size());
      const SparseMatrix* s = element->sparse_matrix(kind);
      bound += s ? static_cast<std::size_t>(s->nonZeros()) : dofs * dofs;
    }
    entries.clear();
    entries.reserve(bound);
    for (std::size_t k = 0; k < elements.size(); ++k) {
      const Element& element = *elements[k];
      if (scale == Scale::StructuralOnly && !element.carries_structural_damping()) continue;
      if (scale == Scale::LossFactor && element.loss_factor() == 0) continue;
      double factor = scale == Scale::LossFactor ? element.loss_factor() : 1.0;
      if (scale == Scale::SpoolSpeed) {
        const int spool = model.element_spool(k);
        if (spool == kNoSpool) continue;
        factor = model.spools()[static_cast<std::size_t>(spool)].speed_ratio;
      }
      if (const SparseMatrix* s = element.sparse_matrix(kind)) {
        check_matrix(element, model.nodes(), *s, factor, which);
        scatter(element, *s, factor, entries);
        continue;
      }
      Matrix m = local(element);
      if (factor != 1.0) m *= factor;  // checked as scaled: a huge speed ratio overflows too
      check_matrix(element, model.nodes(), m, which);
      scatter(element, m, entries);
    }
    return to_sparse(n, entries);
  };
  AssembledMatrices a;
  a.mass = matrix("mass", MatrixKind::Mass, [](const Element& e) { return e.mass(); });
  a.stiffness =
      matrix("stiffness", MatrixKind::Stiffness, [](const Element& e) { return e.stiffness(); });
  a.structural_stiffness = matrix(
      "stiffness", MatrixKind::Stiffness, [](const Element& e) { return e.stiffness(); },
      Scale::StructuralOnly);
  a.damping = matrix("damping", MatrixKind::Damping, [](const Element& e) { return e.damping(); });
  a.loss_factor_stiffness = matrix(
      "stiffness", MatrixKind::Stiffness, [](const Element& e) { return e.stiffness(); },
      Scale::LossFactor);
  a.gyroscopic = matrix(
      "gyroscopic", MatrixKind::Gyroscopic, [](const Element& e) { return e.gyroscopic(); },
      Scale::SpoolSpeed);
  a.spin_acceleration = matrix(
      "spin acceleration", MatrixKind::SpinAcceleration,
      [](const Element& e) { return e.spin_acceleration_stiffness(); }, Scale::SpoolSpeed);
  return a;
}

}  // namespace rubdyn
