#include "io/detail/dmig.hpp"

#include <fmt/format.h>
#include <algorithm>

#include "io/detail/large_field.hpp"

namespace rubdyn::bulk {

GridLookup grids_as_nodes(const std::map<int, Index>& index_of) {
  return [&index_of](const Card& c, std::size_t f, std::string_view what) {
    const int id = c.integer(f, what);
    const auto it = index_of.find(id);
    if (it == index_of.end())
      c.fail(f, what, fmt::format("grid {} is not a node of the model", id));
    return it->second;
  };
}

std::map<std::string, std::vector<const Card*>> dmig_cards(const Deck& deck) {
  std::map<std::string, std::vector<const Card*>> out;
  for (const Card& c : deck.cards)
    if (c.name() == "DMIG") out[c.text(1)].push_back(&c);
  return out;
}

DmigMatrix read_dmig(const std::string& name, const std::vector<const Card*>& cards,
                     const GridLookup& grid) {
  const Card* header = nullptr;
  for (const Card* c : cards)
    if (c->text(2) == "0") {
      if (header) c->fail(2, "0", fmt::format("DMIG {} has two headers", name));
      header = c;
    }
  if (!header) cards.front()->fail(fmt::format("DMIG {} has no header (field 3 = 0)", name));
  const int form = header->integer(3, "IFO");
  if (form != 6 && form != 1)
    header->fail(3, "IFO", "only symmetric (6) and square (1) matrices are supported");
  const int type = header->integer(4, "TIN");
  if (type != 1 && type != 2) header->fail(4, "TIN", "only real matrices (1, 2) are supported");
  // Entries by (grid position, component), both ends.
  std::map<std::pair<Index, Index>, double> entries;
  DmigMatrix out;
  const auto local = [&](const Card& c, std::size_t g, std::size_t comp) {
    const Index node = grid(c, g, "G");
    const std::vector<int> d = c.components(comp, "C");
    if (d.size() != 1) c.fail(comp, "C", "expected one component (1-6)");
    auto at = std::find(out.nodes.begin(), out.nodes.end(), node);
    if (at == out.nodes.end()) at = out.nodes.insert(out.nodes.end(), node);
    return static_cast<Index>(at - out.nodes.begin()) * kDofsPerNode + d[0];
  };
  for (const Card* c : cards) {
    if (c == header) continue;
    const Index column = local(*c, 2, 3);
    for (std::size_t f = 5; f <= c->size(); f += 4) {
      if (c->blank(f)) continue;
      const Index row = local(*c, f, f + 1);
      const double a = c->real(f + 2, "A");
      if (!c->blank(f + 3)) c->fail(f + 3, "B", "a real matrix has no imaginary part");
      if (form == 6 && row != column && entries.count({column, row}))
        c->fail(f, "G", "a symmetric DMIG gives one triangle: this term is given twice");
      entries[{row, column}] += a;
    }
  }
  if (entries.empty()) header->fail(fmt::format("DMIG {} has no entries", name));
  const Index n = static_cast<Index>(out.nodes.size()) * kDofsPerNode;
  std::vector<Eigen::Triplet<double>> t;
  for (const auto& [at, value] : entries) {
    t.emplace_back(at.first, at.second, value);
    if (form == 6 && at.first != at.second) t.emplace_back(at.second, at.first, value);
  }
  out.matrix.resize(n, n);
  out.matrix.setFromTriplets(t.begin(), t.end());
  return out;
}

std::string dmig_text(const std::string& name, SparseMatrix m, const RotorModel& model,
                      DmigComponents components) {
  const auto id = [&](Index dof) {
    return model.nodes()[static_cast<std::size_t>(dof / kDofsPerNode)].id;
  };
  // NASTRAN's component digit of a DOF (ux → 1 … rz → 6), once the matrix is on them.
  const auto component = [&](Index dof) { return static_cast<int>(dof % kDofsPerNode) + 1; };
  if (components == DmigComponents::Global) m = to_global_blocks(model.rotor_frame(), m);
  const auto order = [&](Index dof) { return std::make_pair(id(dof), component(dof)); };
  m.prune(0.0);
  if (m.nonZeros() == 0) return {};
  // Symmetric to round-off (a beam's transformed matrices): one triangle of ½ (M + Mᵀ).
  const SparseMatrix t = m.transpose();
  const bool symmetric = SparseMatrix(m - t).norm() <= 1e-13 * m.norm();
  if (symmetric) m = 0.5 * (m + t);
  std::string out = fmt::format("DMIG    {:<8}0       {:<8}2       0\n", name, symmetric ? 6 : 1);
  for (Index col = 0; col < m.outerSize(); ++col) {
    std::string entries;
    for (SparseMatrix::InnerIterator it(m, col); it; ++it) {
      // One triangle in NASTRAN's order of (grid, component), whatever the rotor frame's.
      if (symmetric && order(it.row()) > order(col)) continue;
      entries += fmt::format("*       {}{}{}\n", large_integer(id(it.row())),
                             large_integer(component(it.row())), large_real(it.value()));
    }
    if (entries.empty()) continue;
    out += fmt::format("DMIG*   {}{}{}\n", fmt::format("{:<16}", name), large_integer(id(col)),
                       large_integer(component(col)));
    out += entries;
  }
  return out;
}

}  // namespace rubdyn::bulk
