#include "rubdyn/model/rotor_model.hpp"

#include <fmt/format.h>

#include "rubdyn/core/error.hpp"

namespace rubdyn {

RotorModel::RotorModel(std::string name, UnitSystem units, std::vector<Node> nodes,
                       std::vector<std::shared_ptr<const Element>> elements, DampingSpec damping)
    : name_(std::move(name)),
      units_(units),
      nodes_(std::move(nodes)),
      elements_(std::move(elements)),
      damping_(damping) {
  if (nodes_.empty()) throw ModelError("a rotor model needs at least one node");
  for (const auto& element : elements_) {
    for (Index n : element->nodes()) {
      if (n < 0 || n >= static_cast<Index>(nodes_.size()))
        throw ModelError(fmt::format("{} element refers to node position {} of {}", element->kind(),
                                     n, nodes_.size()));
    }
  }
}

Index RotorModel::node_index(int id) const {
  for (std::size_t i = 0; i < nodes_.size(); ++i)
    if (nodes_[i].id == id) return static_cast<Index>(i);
  throw ModelError(fmt::format("there is no node {}", id));
}

std::string RotorModel::describe_dof(Index dof) const {
  const auto node = static_cast<std::size_t>(dof / kDofsPerNode);
  const auto kind = static_cast<Dof>(dof % kDofsPerNode);
  return fmt::format("node {} {}", nodes_.at(node).id, dof_name(kind));
}

}  // namespace rubdyn
