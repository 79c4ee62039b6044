// A finite-element model of rotor(s) and the structure around them: nodes, elements, damping,
// spools, fixed DOFs and the unit system. Immutable once built; all changing state (speed,
// displacements) lives elsewhere.
#pragma once

#include <memory>
#include <string>
#include <vector>

#include "rubdyn/core/rotor_frame.hpp"
#include "rubdyn/core/types.hpp"
#include "rubdyn/core/units.hpp"
#include "rubdyn/elements/element.hpp"
#include "rubdyn/model/damping_spec.hpp"
#include "rubdyn/model/linear_constraint.hpp"
#include "rubdyn/model/rigid_link.hpp"
#include "rubdyn/model/spool.hpp"

namespace rubdyn {

/// A node's position in the model's rotor frame (core/rotor_frame.hpp), whose z is the rotor axis:
/// shafts and disks sit on lines parallel to it; the non-rotating structure's nodes may be
/// anywhere. For a rotor along global z it is the global frame.
struct Node {
  int id = 0;      ///< the user's node number
  double z = 0.0;  ///< axial position (length unit)
  double x = 0.0;  ///< lateral position (length unit)
  double y = 0.0;  ///< lateral position (length unit)
};

class RotorModel {
 public:
  /// `spools` empty: the whole model is one spool, "rotor", turning at the reference speed.
  /// Otherwise every spinning element (shaft, disk) must have all its nodes on one spool or all
  /// on none (it does not turn); throws ModelError naming what breaks a rule of spool.hpp.
  /// `fixed_dofs`: global DOFs held at zero (a clamp, NASTRAN's SPC), eliminated exactly: no
  /// analysis solves for them; any order, each once. `rigid_links`: dependent DOFs that follow
  /// an independent node rigidly (model/rigid_link.hpp); a DOF is dependent in one link at most
  /// and is not fixed; links may chain (an independent node dependent in another link), not
  /// loop. `rotor_frame`: the rotor frame, whose z is the rotor axis (core/rotor_frame.hpp); nodes,
  /// elements and DOFs are all given in it, and only what the model names for users
  /// (describe_dof) is in the global frame when the rotor frame is aligned. `constraints`: more
  /// dependent DOFs, each a weighted sum of others (model/linear_constraint.hpp), under the rigid
  /// links' rules (one owner a dependent DOF, not fixed, no loop).
  RotorModel(std::string name, UnitSystem units, std::vector<Node> nodes,
             std::vector<std::shared_ptr<const Element>> elements, DampingSpec damping,
             std::vector<Spool> spools = {}, std::vector<Index> fixed_dofs = {},
             std::vector<RigidLink> rigid_links = {}, RotorFrame rotor_frame = {},
             std::vector<LinearConstraint> constraints = {});

  const std::string& name() const { return name_; }
  UnitSystem units() const { return units_; }
  /// The rotor frame: its z is the rotor axis, and R takes its vectors to the global frame.
  const RotorFrame& rotor_frame() const { return rotor_frame_; }
  const std::vector<Node>& nodes() const { return nodes_; }
  const std::vector<std::shared_ptr<const Element>>& elements() const { return elements_; }
  const DampingSpec& damping() const { return damping_; }
  /// The spools, the reference first; one spool of every node when none was given.
  const std::vector<Spool>& spools() const { return spools_; }
  /// The spool of each node position (an index into spools(), or kNoSpool).
  const std::vector<int>& node_spools() const { return node_spool_; }
  /// The spool element `k` of elements() turns with, or kNoSpool (it does not spin, or its
  /// nodes do not turn).
  int element_spool(std::size_t k) const { return element_spool_.at(k); }
  /// The fixed DOFs, ascending.
  const std::vector<Index>& fixed_dofs() const { return fixed_dofs_; }
  bool is_fixed(Index dof) const;
  const std::vector<RigidLink>& rigid_links() const { return rigid_links_; }
  const std::vector<LinearConstraint>& constraints() const { return constraints_; }
  /// q = P q over every DOF: the identity but on the dependent DOFs of the rigid links and
  /// constraints, whose rows hold their map onto independent DOFs (chains resolved; P² = P).
  /// Empty without links or constraints.
  const SparseMatrix& constraint_map() const { return constraint_map_; }
  /// The dependent DOFs of the rigid links and constraints, ascending.
  const std::vector<Index>& dependent_dofs() const { return dependent_dofs_; }

  /// The same model (nodes, elements, spools, fixed DOFs, links) with another damping model.
  RotorModel with_damping(DampingSpec damping) const;

  Index dof_count() const { return static_cast<Index>(nodes_.size()) * kDofsPerNode; }
  /// Position of node `id` in nodes(); throws ModelError if there is none.
  Index node_index(int id) const;
  /// "node 3 uy" for global DOF index `dof`, named as the rotor frame names it (the global name
  /// when it is aligned, the primed rotor-frame one when it is skew).
  std::string describe_dof(Index dof) const;

 private:
  void assign_spools();
  void check_fixed_dofs();
  void build_constraint_map();

  std::string name_;
  UnitSystem units_;
  std::vector<Node> nodes_;
  std::vector<std::shared_ptr<const Element>> elements_;
  DampingSpec damping_;
  std::vector<Spool> spools_;
  std::vector<int> node_spool_;
  std::vector<int> element_spool_;
  std::vector<Index> fixed_dofs_;
  std::vector<RigidLink> rigid_links_;
  std::vector<LinearConstraint> constraints_;
  SparseMatrix constraint_map_;
  std::vector<Index> dependent_dofs_;
  RotorFrame rotor_frame_;
};

}  // namespace rubdyn
