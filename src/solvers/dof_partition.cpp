#include "rubdyn/solvers/dof_partition.hpp"

#include <algorithm>
#include <map>
#include <numeric>

namespace rubdyn {
namespace {

Index find_root(std::vector<Index>& parent, Index i) {
  while (parent[i] != i) {
    parent[i] = parent[parent[i]];
    i = parent[i];
  }
  return i;
}

}  // namespace

std::vector<std::vector<Index>> coupled_blocks(Index size,
                                               const std::vector<const SparseMatrix*>& matrices) {
  std::vector<Index> parent(static_cast<std::size_t>(size));
  std::iota(parent.begin(), parent.end(), Index{0});
  for (const SparseMatrix* m : matrices) {
    for (Index col = 0; col < m->outerSize(); ++col) {
      for (SparseMatrix::InnerIterator it(*m, col); it; ++it) {
        if (it.value() == 0.0) continue;
        const Index a = find_root(parent, it.row());
        const Index b = find_root(parent, it.col());
        if (a != b) parent[std::max(a, b)] = std::min(a, b);
      }
    }
  }
  std::map<Index, std::vector<Index>> groups;
  for (Index i = 0; i < size; ++i) groups[find_root(parent, i)].push_back(i);
  std::vector<std::vector<Index>> blocks;
  blocks.reserve(groups.size());
  for (auto& [root, dofs] : groups) blocks.push_back(std::move(dofs));
  return blocks;
}

void clear_dofs(SparseMatrix& m, const std::vector<Index>& dofs) {
  if (dofs.empty()) return;
  const auto listed = [&](Index i) { return std::binary_search(dofs.begin(), dofs.end(), i); };
  m.prune([&](Index row, Index col, double) { return !listed(row) && !listed(col); });
}

std::vector<std::vector<Index>> without_dofs(std::vector<std::vector<Index>> blocks,
                                             const std::vector<Index>& dofs) {
  if (dofs.empty()) return blocks;
  std::vector<std::vector<Index>> out;
  for (std::vector<Index>& block : blocks) {
    std::erase_if(block, [&](Index d) { return std::binary_search(dofs.begin(), dofs.end(), d); });
    if (!block.empty()) out.push_back(std::move(block));
  }
  return out;
}

SparseMatrix extract_block(const SparseMatrix& m, const std::vector<Index>& dofs) {
  return extract_block(m, dofs, dofs);
}

SparseMatrix extract_block(const SparseMatrix& m, const std::vector<Index>& rows,
                           const std::vector<Index>& cols) {
  std::vector<Index> local(static_cast<std::size_t>(m.rows()), -1);
  for (std::size_t i = 0; i < rows.size(); ++i)
    local[static_cast<std::size_t>(rows[i])] = static_cast<Index>(i);
  std::vector<Eigen::Triplet<double>> triplets;
  for (std::size_t j = 0; j < cols.size(); ++j) {
    for (SparseMatrix::InnerIterator it(m, cols[j]); it; ++it) {
      const Index i = local[static_cast<std::size_t>(it.row())];
      if (i >= 0) triplets.emplace_back(i, static_cast<Index>(j), it.value());
    }
  }
  SparseMatrix out(static_cast<Index>(rows.size()), static_cast<Index>(cols.size()));
  out.setFromTriplets(triplets.begin(), triplets.end());
  out.makeCompressed();
  return out;
}

}  // namespace rubdyn
