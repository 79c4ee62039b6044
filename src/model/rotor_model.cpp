#include "rubdyn/model/rotor_model.hpp"

#include <fmt/format.h>
#include <algorithm>
#include <cmath>
#include <map>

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

std::string node_ids(const Element& element, const std::vector<Node>& nodes) {
  std::string ids;
  for (const Index n : element.nodes())
    ids += fmt::format("{}{}", ids.empty() ? "" : ", ", nodes[static_cast<std::size_t>(n)].id);
  return ids;
}

}  // namespace

RotorModel::RotorModel(std::string name, UnitSystem units, std::vector<Node> nodes,
                       std::vector<std::shared_ptr<const Element>> elements, DampingSpec damping,
                       std::vector<Spool> spools, std::vector<Index> fixed_dofs,
                       std::vector<RigidLink> rigid_links, RotorFrame rotor_frame,
                       std::vector<LinearConstraint> constraints)
    : name_(std::move(name)),
      units_(units),
      nodes_(std::move(nodes)),
      elements_(std::move(elements)),
      damping_(damping),
      spools_(std::move(spools)),
      fixed_dofs_(std::move(fixed_dofs)),
      rigid_links_(std::move(rigid_links)),
      constraints_(std::move(constraints)),
      rotor_frame_(std::move(rotor_frame)) {
  if (nodes_.empty()) throw ModelError("a rotor model needs at least one node");
  check_damping(damping_);
  for (const auto& element : elements_) {
    for (Index n : element->nodes()) {
      if (n < 0 || n >= static_cast<Index>(nodes_.size()))
        throw ModelError(fmt::format("{} element refers to node position {} of {}", element->kind(),
                                     n, nodes_.size()));
    }
  }
  assign_spools();
  check_fixed_dofs();
  build_constraint_map();
}

void RotorModel::build_constraint_map() {
  if (rigid_links_.empty() && constraints_.empty()) return;
  const auto node_count = static_cast<Index>(nodes_.size());
  // Each dependent DOF's row: coefficients on the independent node's DOFs, u_d = u_i + θ_i × r
  // and θ_d = θ_i, with r = x_d − x_i.
  std::map<Index, std::vector<std::pair<Index, double>>> rows;
  std::map<Index, std::string> owner;
  for (const RigidLink& link : rigid_links_) {
    if (link.independent < 0 || link.independent >= node_count)
      throw ModelError(fmt::format("{}: its independent node position {} is outside the model",
                                   link.name, link.independent));
    if (link.dependent.empty() || link.components.empty())
      throw ModelError(fmt::format("{}: it needs dependent nodes and components", link.name));
    const Node& i = nodes_[static_cast<std::size_t>(link.independent)];
    for (Index d : link.dependent) {
      if (d < 0 || d >= node_count || d == link.independent)
        throw ModelError(fmt::format(
            "{}: a dependent node must be another node of the model (position {})", link.name, d));
      const Node& n = nodes_[static_cast<std::size_t>(d)];
      const Eigen::Vector3d r(n.x - i.x, n.y - i.y, n.z - i.z);
      for (Dof c : link.components) {
        const Index dof = global_dof(d, c);
        if (is_fixed(dof))
          throw ModelError(fmt::format("{}: {} is fixed; a dependent DOF cannot be", link.name,
                                       describe_dof(dof)));
        if (const auto it = owner.find(dof); it != owner.end())
          throw ModelError(fmt::format("{} is dependent in both {} and {}", describe_dof(dof),
                                       it->second, link.name));
        owner[dof] = link.name;
        const auto at = [&](Dof k) { return global_dof(link.independent, k); };
        auto& row = rows[dof];
        switch (c) {
          case Dof::Ux:
            row = {{at(Dof::Ux), 1.0}, {at(Dof::Ry), r.z()}, {at(Dof::Rz), -r.y()}};
            break;
          case Dof::Uy:
            row = {{at(Dof::Uy), 1.0}, {at(Dof::Rz), r.x()}, {at(Dof::Rx), -r.z()}};
            break;
          case Dof::Uz:
            row = {{at(Dof::Uz), 1.0}, {at(Dof::Rx), r.y()}, {at(Dof::Ry), -r.x()}};
            break;
          default:
            row = {{at(c), 1.0}};
        }
      }
    }
  }
  for (const LinearConstraint& c : constraints_) {
    const Index dof = c.dependent;
    if (dof < 0 || dof >= dof_count())
      throw ModelError(fmt::format("{}: its dependent DOF {} is outside the model's {} DOFs",
                                   c.name, dof, dof_count()));
    if (is_fixed(dof))
      throw ModelError(
          fmt::format("{}: {} is fixed; a dependent DOF cannot be", c.name, describe_dof(dof)));
    if (const auto it = owner.find(dof); it != owner.end())
      throw ModelError(
          fmt::format("{} is dependent in both {} and {}", describe_dof(dof), it->second, c.name));
    owner[dof] = c.name;
    std::map<Index, double> row;
    for (const auto& [j, a] : c.terms) {
      if (j < 0 || j >= dof_count())
        throw ModelError(fmt::format("{}: a term's DOF {} is outside the model's {} DOFs", c.name,
                                     j, dof_count()));
      if (j == dof)
        throw ModelError(fmt::format("{}: {} is its dependent DOF and one of its terms", c.name,
                                     describe_dof(dof)));
      if (!std::isfinite(a))
        throw ModelError(
            fmt::format("{}: the coefficient of {} is not finite", c.name, describe_dof(j)));
      row[j] += a;
    }
    rows[dof].assign(row.begin(), row.end());
  }
  // Chains: a row that names a dependent DOF takes that DOF's row in its place, until none does
  // (at most one pass per link or constraint; more means a loop).
  for (std::size_t pass = 0;; ++pass) {
    bool changed = false;
    for (auto& [dof, row] : rows) {
      std::map<Index, double> resolved;
      for (const auto& [j, a] : row) {
        const auto sub = rows.find(j);
        if (sub == rows.end()) {
          resolved[j] += a;
          continue;
        }
        if (sub->first == dof)
          throw ModelError(fmt::format("the rigid links and constraints make {} depend on itself",
                                       describe_dof(dof)));
        for (const auto& [k, b] : sub->second) resolved[k] += a * b;
        changed = true;
      }
      row.assign(resolved.begin(), resolved.end());
    }
    if (!changed) break;
    if (pass > rigid_links_.size() + constraints_.size())
      throw ModelError("the rigid links and constraints form a loop: a DOF depends on itself");
  }
  std::vector<Eigen::Triplet<double>> t;
  for (Index k = 0; k < dof_count(); ++k)
    if (!rows.count(k)) t.emplace_back(k, k, 1.0);
  for (const auto& [dof, row] : rows) {
    dependent_dofs_.push_back(dof);
    for (const auto& [j, a] : row)
      if (a != 0.0) t.emplace_back(dof, j, a);
  }
  constraint_map_.resize(dof_count(), dof_count());
  constraint_map_.setFromTriplets(t.begin(), t.end());
}

void RotorModel::check_fixed_dofs() {
  std::sort(fixed_dofs_.begin(), fixed_dofs_.end());
  for (std::size_t i = 0; i < fixed_dofs_.size(); ++i) {
    const Index dof = fixed_dofs_[i];
    if (dof < 0 || dof >= dof_count())
      throw ModelError(
          fmt::format("fixed DOF {} is outside the model's {} DOFs", dof, dof_count()));
    if (i > 0 && fixed_dofs_[i - 1] == dof)
      throw ModelError(fmt::format("{} is fixed twice", describe_dof(dof)));
  }
  if (static_cast<Index>(fixed_dofs_.size()) == dof_count())
    throw ModelError("every DOF of the model is fixed: nothing is left to move");
}

bool RotorModel::is_fixed(Index dof) const {
  return std::binary_search(fixed_dofs_.begin(), fixed_dofs_.end(), dof);
}

void RotorModel::assign_spools() {
  const auto node_count = static_cast<Index>(nodes_.size());
  if (spools_.empty()) {
    Spool whole{"rotor", 1.0, {}};
    for (Index n = 0; n < node_count; ++n) whole.nodes.push_back(n);
    spools_.push_back(std::move(whole));
  }
  node_spool_.assign(nodes_.size(), kNoSpool);
  for (std::size_t s = 0; s < spools_.size(); ++s) {
    const Spool& spool = spools_[s];
    if (spool.name.empty()) throw ModelError(fmt::format("spool {} has no name", s + 1));
    for (std::size_t other = 0; other < s; ++other)
      if (spools_[other].name == spool.name)
        throw ModelError(fmt::format("spool \"{}\" is defined twice", spool.name));
    if (!std::isfinite(spool.speed_ratio) || spool.speed_ratio == 0.0)
      throw ModelError(fmt::format("spool \"{}\": the speed ratio must be finite and not 0, got {}",
                                   spool.name, spool.speed_ratio));
    if (s == 0 && spool.speed_ratio != 1.0)
      throw ModelError(fmt::format(
          "spool \"{}\" is the reference spool (the first): its speed ratio is 1, got {}",
          spool.name, spool.speed_ratio));
    if (spool.nodes.empty()) throw ModelError(fmt::format("spool \"{}\" has no nodes", spool.name));
    for (Index n : spool.nodes) {
      if (n < 0 || n >= node_count)
        throw ModelError(fmt::format("spool \"{}\" refers to node position {} of {}", spool.name, n,
                                     node_count));
      int& owner = node_spool_[static_cast<std::size_t>(n)];
      if (owner == static_cast<int>(s))
        throw ModelError(fmt::format("spool \"{}\" lists node {} twice", spool.name,
                                     nodes_[static_cast<std::size_t>(n)].id));
      if (owner != kNoSpool)
        throw ModelError(fmt::format("node {} is on two spools, \"{}\" and \"{}\"",
                                     nodes_[static_cast<std::size_t>(n)].id,
                                     spools_[static_cast<std::size_t>(owner)].name, spool.name));
      owner = static_cast<int>(s);
    }
  }
  // A spinning element turns with the spool of its nodes; across two spools, or from a spool to
  // a node that stands still, it has no one speed for its gyroscopic terms.
  element_spool_.assign(elements_.size(), kNoSpool);
  for (std::size_t k = 0; k < elements_.size(); ++k) {
    const Element& element = *elements_[k];
    if (!element.spins()) continue;
    const int first = node_spool_[static_cast<std::size_t>(element.nodes().front())];
    for (Index n : element.nodes()) {
      const int spool = node_spool_[static_cast<std::size_t>(n)];
      if (spool == first) continue;
      const auto describe = [&](int s) {
        return s == kNoSpool
                   ? std::string("no spool (it does not turn)")
                   : fmt::format("spool \"{}\"", spools_[static_cast<std::size_t>(s)].name);
      };
      throw ModelError(fmt::format(
          "the {} element at node(s) {} spans {} and {}: a spinning element's nodes must all be "
          "on one spool (an intershaft bearing is a support between two spools' nodes)",
          element.kind(), node_ids(element, nodes_), describe(first), describe(spool)));
    }
    element_spool_[k] = first;
  }
}

RotorModel RotorModel::with_damping(DampingSpec damping) const {
  return RotorModel(name_, units_, nodes_, elements_, damping, spools_, fixed_dofs_, rigid_links_,
                    rotor_frame_, constraints_);
}

Index RotorModel::node_index(int id) const {
  for (std::size_t i = 0; i < nodes_.size(); ++i)
    if (nodes_[i].id == id) return static_cast<Index>(i);
  throw ModelError(fmt::format("there is no node {}", id));
}

std::string RotorModel::describe_dof(Index dof) const {
  const auto node = static_cast<std::size_t>(dof / kDofsPerNode);
  const auto kind = static_cast<Dof>(dof % kDofsPerNode);
  return fmt::format("node {} {}", nodes_.at(node).id, rotor_frame_.dof_name(kind));
}

}  // namespace rubdyn
