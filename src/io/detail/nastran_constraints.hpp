// NASTRAN's constraint equations as the importer reads them: MPC (Σ A_i u_i = 0), RBE3 (a
// reference grid's motion as the weighted average of other grids'), and an SPC along a skew
// direction, each as linear constraints (model/linear_constraint.hpp) that the model eliminates
// exactly. Private to the io library (nastran_import.cpp calls it).
#pragma once

#include <array>
#include <functional>
#include <map>
#include <vector>

#include "io/detail/bulk_data.hpp"
#include "rubdyn/model/linear_constraint.hpp"

namespace rubdyn::bulk {

/// What the constraint cards need of the deck's grids, in the model's (rotor) frame.
struct ConstraintGrids {
  GridLookup grid;  ///< a card's grid field as a node position
  /// The unit direction of component c (0-5; 3-5 the rotations) of a node, in its displacement
  /// system (CD).
  std::function<Eigen::Vector3d(Index node, int c)> direction;
  std::function<Eigen::Vector3d(Index node)> position;  ///< a node's position (length unit)
};

/// Σ a_j q_j = 0 solved for the DOF among `candidates` with the largest |a_j|: that DOF depends
/// on the others. `where` and `what` name it in errors (an InputError at `card`'s `field`).
LinearConstraint solve_for_largest(const std::map<Index, double>& equation,
                                   const std::vector<Index>& candidates, std::string name,
                                   const Card& card, std::size_t field, std::string_view what);

/// m (1 to 3) equations on one triplet of a node's model DOFs `dofs` (its translations or its
/// rotations), row i: n_i · u = Σ rhs[i] (terms on other DOFs), n_i orthonormal (a displacement
/// system's directions): solved for the m DOFs of u whose columns of N are best conditioned,
/// each a constraint named `name` on the other DOFs of the triplet and the right-hand sides.
std::vector<LinearConstraint> solve_on_triplet(const std::vector<Eigen::Vector3d>& n,
                                               const std::vector<std::map<Index, double>>& rhs,
                                               const std::array<Index, 3>& dofs,
                                               const std::string& name);

/// One MPC card (SID G1 C1 A1 G2 C2 A2, continued with G C A triplets in fields 2-4 and 5-7 of
/// each line): Σ A_i u_i = 0, the first grid's component dependent (solved for its largest
/// model DOF when its displacement system is skew). InputError at the card.
LinearConstraint multipoint_constraint(const Card& mpc, const ConstraintGrids& grids);

/// One RBE3 card: the reference grid's REFC components, each a constraint on the independent
/// grids' components (the weighted least-squares rigid motion that fits them). InputError at
/// the card (UM, independent grids that cannot fix a REFC component).
std::vector<LinearConstraint> interpolation_constraints(const Card& rbe3,
                                                        const ConstraintGrids& grids);

}  // namespace rubdyn::bulk
