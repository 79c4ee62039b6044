// A rotor finite-element model: nodes on the z axis, elements, damping and the unit system.
// Immutable once built; all changing state (speed, displacements) lives elsewhere.
#pragma once

#include <memory>
#include <string>
#include <vector>

#include "rubdyn/core/types.hpp"
#include "rubdyn/core/units.hpp"
#include "rubdyn/elements/element.hpp"
#include "rubdyn/model/damping_spec.hpp"

namespace rubdyn {

struct Node {
  int id = 0;      ///< the user's node number
  double z = 0.0;  ///< axial position (length unit)
};

class RotorModel {
 public:
  RotorModel(std::string name, UnitSystem units, std::vector<Node> nodes,
             std::vector<std::shared_ptr<const Element>> elements, DampingSpec damping);

  const std::string& name() const { return name_; }
  UnitSystem units() const { return units_; }
  const std::vector<Node>& nodes() const { return nodes_; }
  const std::vector<std::shared_ptr<const Element>>& elements() const { return elements_; }
  const DampingSpec& damping() const { return damping_; }

  Index dof_count() const { return static_cast<Index>(nodes_.size()) * kDofsPerNode; }
  /// Position of node `id` in nodes(); throws ModelError if there is none.
  Index node_index(int id) const;
  /// "node 3 uy" for global DOF index `dof`.
  std::string describe_dof(Index dof) const;

 private:
  std::string name_;
  UnitSystem units_;
  std::vector<Node> nodes_;
  std::vector<std::shared_ptr<const Element>> elements_;
  DampingSpec damping_;
};

}  // namespace rubdyn
