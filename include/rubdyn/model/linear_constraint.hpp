// A linear multipoint constraint (NASTRAN's MPC, an RBE3's reference DOFs, an SPC along a skew
// direction): one dependent DOF equal to a weighted sum of other DOFs, q_d = Σ c_j q_j.
// Eliminated exactly with the rigid links: the dependent DOF is expressed by the others
// (q = P q), never solved for (model/rotor_model.hpp).
#pragma once

#include <string>
#include <utility>
#include <vector>

#include "rubdyn/core/types.hpp"

namespace rubdyn {

struct LinearConstraint {
  std::string name;     ///< for messages ("MPC 7", "RBE3 12", "constraint[2]")
  Index dependent = 0;  ///< the dependent DOF (a DOF index of the model, rotor frame)
  /// The DOFs it follows and their coefficients c_j: the dependent DOF's unit over the DOF's
  /// (1 between two translations, a length from a rotation to a translation). A fixed DOF may
  /// be a term (it is zero); the dependent DOF may not.
  std::vector<std::pair<Index, double>> terms;
};

}  // namespace rubdyn
