// A rigid link (NASTRAN's RBE2): dependent nodes that move with an independent node as one rigid
// body on the DOF components given. Eliminated exactly: the dependent DOFs are expressed by the
// independent ones (q = P q_independent), never solved for (model/rotor_model.hpp).
#pragma once

#include <string>
#include <vector>

#include "rubdyn/core/types.hpp"

namespace rubdyn {

struct RigidLink {
  std::string name;              ///< for messages ("RBE2 5", "rigid_link[2]")
  Index independent = 0;         ///< node position
  std::vector<Index> dependent;  ///< node positions
  std::vector<Dof> components;   ///< the dependent nodes' DOFs that follow (all six: a body)
};

}  // namespace rubdyn
