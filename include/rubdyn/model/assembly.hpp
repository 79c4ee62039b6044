// Global assembly of the element matrices (sparse; dense views are taken where a solver wants
// them).
#pragma once

#include "rubdyn/core/types.hpp"
#include "rubdyn/model/rotor_model.hpp"

namespace rubdyn {

struct AssembledMatrices {
  SparseMatrix mass;                  ///< M
  SparseMatrix stiffness;             ///< K (all elements)
  SparseMatrix structural_stiffness;  ///< the part of K that structural damping g acts on (shafts)
  SparseMatrix damping;               ///< C of the discrete dampers (supports)
  SparseMatrix gyroscopic;            ///< G (multiplies Ω q̇)
  SparseMatrix spin_acceleration;     ///< Kst (multiplies Ω̇ q)
};

AssembledMatrices assemble(const RotorModel& model);

}  // namespace rubdyn
