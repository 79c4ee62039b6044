// The interface loads of a transient, for the airframe model: the loads the engine puts on the
// structure at the supports and casing contacts a study names ([output] interface_loads), as
// NASTRAN time-dependent loads (TABLED1 + TLOAD1 + DAREA, combined by one DLOAD) ready to
// INCLUDE. Global frame, model units, the times of the recorded history.
#pragma once

#include <string>

#include "rubdyn/analysis/transient_analysis.hpp"
#include "rubdyn/study/study.hpp"

namespace rubdyn {

/// The bulk data of the loads named in study.interface_loads (docs/input.md §7.6): for a
/// support, the load it transmits to ground or to its second node (K_e q + C_e q̇), on that
/// node (a grounded support: its own node, where the airframe holds it); for an interaction,
/// the opposite of its load on the rotor node, on its case node (the rotor node for a rigid
/// casing). Each nonzero component is one DAREA, TABLED1 and TLOAD1 of id
/// first_id + 10 k + c (k the load's position in the list, c = 1..6 the component), and the
/// DLOAD first_id sums them. Throws ModelError naming a load the result does not hold.
std::string interface_loads_bulk(const Study& study, const TransientResult& result);

}  // namespace rubdyn
