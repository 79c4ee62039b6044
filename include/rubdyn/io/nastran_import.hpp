// Imports a NASTRAN bulk-data deck as a rubdyn model: grids, beams and rods, masses, springs,
// dampers, bushings and single-point constraints, with NASTRAN's own element conventions
// (lumped mass unless PARAM COUPMASS 1, CBAR without shear unless K1/K2 are given, PARAM WTMASS
// applied). The cards, fields and conventions are listed in docs/nastran.md. Decks carry no
// units: the caller states the unit system the deck's numbers are in.
#pragma once

#include <map>
#include <optional>
#include <string>
#include <string_view>
#include <vector>

#include "rubdyn/core/units.hpp"
#include "rubdyn/model/loads.hpp"
#include "rubdyn/model/rotor_model.hpp"

namespace rubdyn {

struct NastranImport {
  RotorModel model;
  /// What the import ignored or assumed, one line each (ignored parameters and output cards,
  /// AUTOSPC's constraints, the case control entries not used).
  std::vector<std::string> notes;
  std::optional<std::string> solution;  ///< SOL's value as written ("103", "SEMODES")
  /// FORCE and MOMENT sets by their SID (global DOF, force or moment unit).
  std::map<int, std::vector<NodalLoad>> load_sets;
  std::optional<int> load_set;  ///< case control LOAD = n
};

/// True if `path` ends in .bdf, .dat, .nas or .blk (any case): a deck, not a TOML model.
bool is_nastran_deck(const std::string& path);

/// Reads the deck at `path` and its INCLUDE files. Throws InputError naming file, line and
/// card for anything it cannot import exactly (an unsupported card, a missing property, a
/// duplicate id, a bad number).
NastranImport import_nastran_deck(const std::string& path, UnitSystem units);
/// The same from text; INCLUDE paths are relative to `directory`.
NastranImport import_nastran_string(std::string_view text, const std::string& source_name,
                                    UnitSystem units, const std::string& directory = ".");

}  // namespace rubdyn
