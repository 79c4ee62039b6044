#include "rubdyn/model/rotor_model.hpp"

#include <fmt/format.h>

#include "rubdyn/core/error.hpp"

namespace rubdyn {
namespace {

// The study reader's rules for the damping models, for models and studies built in code.
void check_damping(const DampingSpec& damping) {
  if (const auto* s = std::get_if<StructuralDamping>(&damping)) {
    if (!(s->g >= 0))
      throw ModelError(fmt::format("structural damping: expected g >= 0, got {}", s->g));
    if (s->reference_frequency && !(*s->reference_frequency > 0))
      throw ModelError("structural damping: the reference frequency must be > 0");
  } else if (const auto* m = std::get_if<ModalDamping>(&damping)) {
    if (!(m->zeta >= 0 && m->zeta < 1))
      throw ModelError(fmt::format("modal damping: expected 0 <= zeta < 1, got {}", m->zeta));
  } else if (const auto* r = std::get_if<RayleighDamping>(&damping)) {
    if (!(r->alpha >= 0 && r->beta >= 0))
      throw ModelError(fmt::format("Rayleigh damping: expected alpha, beta >= 0, got {} and {}",
                                   r->alpha, r->beta));
  }
}

}  // namespace

RotorModel::RotorModel(std::string name, UnitSystem units, std::vector<Node> nodes,
                       std::vector<std::shared_ptr<const Element>> elements, DampingSpec damping)
    : name_(std::move(name)),
      units_(units),
      nodes_(std::move(nodes)),
      elements_(std::move(elements)),
      damping_(damping) {
  if (nodes_.empty()) throw ModelError("a rotor model needs at least one node");
  check_damping(damping_);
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
