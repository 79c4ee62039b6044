#include "io/detail/dmig.hpp"

#include <fmt/format.h>
#include <algorithm>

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
                     const GridLookup& grid, RotorAxis axis) {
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
    return static_cast<Index>(at - out.nodes.begin()) * kDofsPerNode +
           static_cast<Index>(model_dof_kind(axis, static_cast<Dof>(d[0])));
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
  out.matrix = Matrix::Zero(n, n);
  for (const auto& [at, value] : entries) {
    out.matrix(at.first, at.second) += value;
    if (form == 6 && at.first != at.second) out.matrix(at.second, at.first) += value;
  }
  return out;
}

}  // namespace rubdyn::bulk
