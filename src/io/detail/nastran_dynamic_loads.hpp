// NASTRAN's time-dependent loads as the importer reads them: DLOAD combinations of TLOAD1
// (a TABLED1 in time) and TLOAD2 (a pulse), each over the DAREA entries or the FORCE and MOMENT
// set its EXCITEID names. Private to the io library (nastran_import.cpp calls it).
#pragma once

#include <map>
#include <vector>

#include "io/detail/bulk_data.hpp"
#include "rubdyn/core/rotor_axis.hpp"
#include "rubdyn/io/nastran_import.hpp"

namespace rubdyn::bulk {

/// A TABLED1's points: LINEAR axes, EXTRAP 0 (extended along its end segments) or 1 (held), x
/// not decreasing (a repeated x is a jump). InputError at the card for anything else.
DeckTable read_tabled1(const Card& c);

/// The loads of dynamic load set `set` (a DLOAD's SID, or a TLOAD1/TLOAD2 SID), chosen at
/// `where` (the case control's DLOAD line). `static_sets` are the deck's FORCE and MOMENT sets,
/// already in the rotor frame; DAREA components are global, turned into the rotor frame of a
/// rotor along `axis`.
std::vector<DeckDynamicLoad> dynamic_loads(const Deck& deck, int set, const SourceLocation& where,
                                           const GridLookup& grid,
                                           const std::map<int, std::vector<NodalLoad>>& static_sets,
                                           RotorAxis axis = RotorAxis::Z);

}  // namespace rubdyn::bulk
