#include "rubdyn/analysis/support_loads.hpp"

#include <fmt/format.h>

#include <map>

namespace rubdyn {

std::vector<SupportLoadPath> support_load_paths(const RotorModel& model) {
  std::vector<SupportLoadPath> out;
  std::map<std::string, int> seen;
  for (const auto& e : model.elements()) {
    if (!e->transmits_support_load()) continue;
    SupportLoadPath p;
    p.node = e->nodes().front();
    p.name = e->name().empty() ? fmt::format("support_node_{}", model.nodes()[p.node].id)
                               : std::string(e->name());
    if (const int n = ++seen[p.name]; n > 1) p.name += fmt::format("_{}", n);
    for (Index node : e->nodes())
      for (int d = 0; d < kDofsPerNode; ++d) p.dofs.push_back(node * kDofsPerNode + d);
    p.stiffness = e->stiffness();
    p.damping = e->damping();
    out.push_back(std::move(p));
  }
  return out;
}

}  // namespace rubdyn
