#include "rubdyn/model/assembly.hpp"

#include <vector>

namespace rubdyn {
namespace {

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

AssembledMatrices assemble(const RotorModel& model) {
  Triplets m, k, ks, c, g, kst;
  for (const auto& element : model.elements()) {
    scatter(*element, element->mass(), m);
    const Matrix stiffness = element->stiffness();
    scatter(*element, stiffness, k);
    if (element->carries_structural_damping()) scatter(*element, stiffness, ks);
    scatter(*element, element->damping(), c);
    scatter(*element, element->gyroscopic(), g);
    scatter(*element, element->spin_acceleration_stiffness(), kst);
  }
  const Index n = model.dof_count();
  return {to_sparse(n, m), to_sparse(n, k), to_sparse(n, ks),
          to_sparse(n, c), to_sparse(n, g), to_sparse(n, kst)};
}

}  // namespace rubdyn
