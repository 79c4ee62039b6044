// A rubdyn model written as a NASTRAN deck for a structures team's model: its grids, its fixed
// DOFs (SPC1), its rigid links (RBE2) and its matrices as DMIG — stiffness K2GG, mass M2GG and
// damping B2GG — in large field, 12 or 13 significant digits. At a spin speed Ω the damping DMIG is
// C + Ω G (unsymmetric where the rotor's gyroscopic terms are), so the deck is the engine at that
// speed; at rest G is left out. Speed-dependent supports are taken at Ω. Reading the deck back
// (nastran_import.hpp) gives the model's matrices to the digits written (docs/nastran.md §7).
#pragma once

#include <string>
#include <vector>

#include "rubdyn/model/rotor_model.hpp"
#include "rubdyn/study/study.hpp"

namespace rubdyn {

struct NastranExportOptions {
  double speed = 0;    ///< Ω (rad/s) of the reference spool: B2GG = C(Ω) + Ω G, K2GG = K(Ω)
  std::string source;  ///< what the model was read from, for the deck's header comment
  /// Node ids to condense the model onto (analysis/guyan_reduction.hpp): the deck then holds
  /// these grids only, with the reduced matrices. Empty: the whole model.
  std::vector<int> boundary = {};
  /// A study's interactions, written as CGAP + PGAP (gap elements) and NLRGAP + TABLED1 (radial
  /// gaps, with NONLINEAR = 1), each to its case node or to a new clamped grid (a rigid
  /// casing). They act in NASTRAN's nonlinear transient: the deck's SOL 103 leaves them out.
  std::vector<InteractionSpec> interactions = {};
};

/// The model as a complete deck (executive, case control selecting the DMIGs and SPC 1, bulk
/// data). Throws ModelError for a node id NASTRAN cannot hold (not in 1 … 99999999), and for a
/// boundary the model cannot be condensed onto (guyan_reduce's errors, a node it lacks), and for
/// an interaction no NASTRAN card holds (a bladed disk, a contact law NLRGAP has no field for),
/// or one on a condensed model.
std::string model_to_bulk_data(const RotorModel& model, const NastranExportOptions& options = {});

}  // namespace rubdyn
