// NASTRAN's constraint equations as the importer reads them: MPC (Σ A_i u_i = 0), RBE3 (a
// reference grid's motion as the weighted average of other grids'), and an SPC along a skew
// direction, each as linear constraints (model/linear_constraint.hpp) that the model eliminates
// exactly. Private to the io library (nastran_import.cpp calls it).
#pragma once

#include <array>
#include <functional>
#include <map>
#include <optional>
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

/// One equation on a triplet of a node's model DOFs (its translations, first = 0, or its
/// rotations, first = 3): left · u = Σ rhs (terms on DOFs off the triplet). Every constraint
/// card gives such equations, and the importer solves each triplet's together (solve_triplet),
/// so that cards on one skew triplet (an SPC, an MPC, an RBE2) never claim the same DOF.
struct TripletEquation {
  Index node = 0;
  int first = 0;
  Eigen::Vector3d left = Eigen::Vector3d::Zero();
  std::map<Index, double> rhs;
};

/// A triplet's equations solved together for as many of its `free` DOFs (those not fixed), the
/// choice whose columns are best conditioned: each a constraint named `name` on the triplet's
/// other free DOFs and the right-hand sides. Nothing when they are not independent on the free
/// DOFs (or outnumber them).
std::optional<std::vector<LinearConstraint>> solve_triplet(
    const std::vector<TripletEquation>& equations, const std::array<bool, 3>& free,
    const std::string& name);

/// One MPC card (SID G1 C1 A1 G2 C2 A2, continued with G C A triplets in fields 2-4 and 5-7 of
/// each line): Σ A_i u_i = 0, on the first grid's triplet of its first component. InputError
/// at the card.
TripletEquation multipoint_constraint(const Card& mpc, const ConstraintGrids& grids);

/// One RBE3 card's equations, and the DOFs they are solved for.
struct Interpolation {
  /// The reference grid's REFC components, each an equation on the independent grids'
  /// components (the weighted least-squares rigid motion that fits them).
  std::vector<TripletEquation> equations;
  /// The UM components as model DOFs, as many as the equations: the dependent ones in place of
  /// the REFC components. Empty without UM.
  std::vector<Index> dependent;
};

/// One RBE3 card. InputError at the card: independent grids that cannot fix a REFC component;
/// UM components that are not the RBE3's own (REFGRID's REFC, or a Ci of the grids Gi,j), not
/// as many as REFC's, or skew to the model's DOFs (a displacement system).
Interpolation interpolation_constraints(const Card& rbe3, const ConstraintGrids& grids);

/// Equations solved together for the model DOFs `dependent` (as many as the equations), each a
/// constraint named `name` on the other DOFs. Nothing when they cannot be solved for them.
std::optional<std::vector<LinearConstraint>> solve_for(
    const std::vector<TripletEquation>& equations, const std::vector<Index>& dependent,
    const std::string& name);

}  // namespace rubdyn::bulk
