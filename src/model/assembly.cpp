#include "rubdyn/model/assembly.hpp"

#include <fmt/format.h>
#include <cmath>
#include <vector>

#include "rubdyn/core/error.hpp"

namespace rubdyn {
namespace {

void check_matrix(const Element& element, const std::vector<Node>& nodes, const Matrix& m,
                  const char* which) {
  const bool finite = m.allFinite();
  const double largest = finite ? m.cwiseAbs().maxCoeff() : 0.0;
  if (finite && largest <= kMatrixEntryLimit) return;
  std::string ids;
  for (const Index n : element.nodes())
    ids += fmt::format("{}{}", ids.empty() ? "" : ", ", nodes[static_cast<std::size_t>(n)].id);
  throw ModelError(fmt::format(
      "the {} matrix of the {} element at node(s) {} {}: an input (a material constant, a "
      "dimension, a node's z, a mass or a coefficient) is too large or too small for double "
      "precision",
      which, element.kind(), ids,
      finite ? fmt::format("has an entry of {:.3g}, beyond ±{:g}", largest, kMatrixEntryLimit)
             : std::string("is not finite (inf or NaN)")));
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

SparseMatrix to_sparse(Index n, const Triplets& triplets) {
  SparseMatrix m(n, n);
  m.setFromTriplets(triplets.begin(), triplets.end());
  m.makeCompressed();
  return m;
}

}  // namespace

void check_element_matrices(const Element& element, const std::vector<Node>& nodes) {
  check_matrix(element, nodes, element.mass(), "mass");
  check_matrix(element, nodes, element.stiffness(), "stiffness");
  check_matrix(element, nodes, element.damping(), "damping");
  check_matrix(element, nodes, element.gyroscopic(), "gyroscopic");
  check_matrix(element, nodes, element.spin_acceleration_stiffness(), "spin acceleration");
}

AssembledMatrices assemble(const RotorModel& model) {
  Triplets m, k, ks, c, g, kst;
  for (const auto& element : model.elements()) {
    const Matrix mass = element->mass(), stiffness = element->stiffness();
    const Matrix damping = element->damping(), gyroscopic = element->gyroscopic();
    const Matrix spin_acceleration = element->spin_acceleration_stiffness();
    check_matrix(*element, model.nodes(), mass, "mass");
    check_matrix(*element, model.nodes(), stiffness, "stiffness");
    check_matrix(*element, model.nodes(), damping, "damping");
    check_matrix(*element, model.nodes(), gyroscopic, "gyroscopic");
    check_matrix(*element, model.nodes(), spin_acceleration, "spin acceleration");
    scatter(*element, mass, m);
    scatter(*element, stiffness, k);
    if (element->carries_structural_damping()) scatter(*element, stiffness, ks);
    scatter(*element, damping, c);
    scatter(*element, gyroscopic, g);
    scatter(*element, spin_acceleration, kst);
  }
  const Index n = model.dof_count();
  return {to_sparse(n, m), to_sparse(n, k), to_sparse(n, ks),
          to_sparse(n, c), to_sparse(n, g), to_sparse(n, kst)};
}

}  // namespace rubdyn
