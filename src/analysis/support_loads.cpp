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
    if (auto support = std::dynamic_pointer_cast<const SpringDamper>(e);
        support && support->speed_dependent())
      p.speed_table = std::move(support);
    out.push_back(std::move(p));
  }
  return out;
}

Matrix SupportLoadPath::stiffness_at(double speed) const {
  return speed_table ? speed_table->stiffness_at(speed) : stiffness;
}

Matrix SupportLoadPath::damping_at(double speed) const {
  return speed_table ? speed_table->damping_at(speed) : damping;
}

Eigen::Matrix<Complex, 6, 1> support_load_amplitude(const SupportLoadPath& support,
                                                    const ComplexVector& amplitudes, double speed) {
  ComplexVector q(static_cast<Index>(support.dofs.size()));
  for (std::size_t i = 0; i < support.dofs.size(); ++i)
    q[static_cast<Index>(i)] = amplitudes[support.dofs[i]];
  const ComplexVector load = support.stiffness_at(speed).cast<Complex>() * q +
                             Complex(0.0, speed) * (support.damping_at(speed).cast<Complex>() * q);
  return load.head<6>();
}

}  // namespace rubdyn
