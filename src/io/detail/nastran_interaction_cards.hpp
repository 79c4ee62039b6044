// A study's interactions as NASTRAN bulk data, for the model deck nastran_export.cpp writes: a
// gap element as CGAP + PGAP (its axis as a CORD2R's x), a gap ring as its elements' CGAPs, a
// radial gap as NLRGAP with its TABLED1s, each to a housing grid (a new clamped grid for a rigid
// casing). Reading the deck back (nastran_import.hpp) gives the same interactions (a gap ring as
// its gap elements). Private to the io library.
#pragma once

#include <string>
#include <vector>

#include "rubdyn/model/rotor_model.hpp"
#include "rubdyn/study/study.hpp"

namespace rubdyn::bulk {

struct InteractionCards {
  std::string bulk;          ///< the cards, large field
  std::string case_control;  ///< NONLINEAR = n when there are radial gaps, else empty
  std::vector<int> clamped;  ///< the new housing grids, for SPC set 1
};

/// The CORD2R a deck of a model with a skew rotor axis takes as its rotor frame: every grid's
/// displacement system (CD), so that its components are the model's DOFs.
inline constexpr int kRotorFrameSystem = 1;

/// The interactions' cards. `first_element` is the first element id free in the deck (its
/// RBE2s take the ones before). Throws ModelError naming an interaction NASTRAN's cards cannot
/// hold as rubdyn runs it (a bladed disk, a contact law, friction or casing a card has no field
/// for, or an NLRGAP about a skew rotor axis: its plane is a basic one).
InteractionCards interaction_cards(const RotorModel& model,
                                   const std::vector<InteractionSpec>& interactions,
                                   int first_element);

}  // namespace rubdyn::bulk
