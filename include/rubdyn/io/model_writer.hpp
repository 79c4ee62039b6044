// Writes a model as a TOML model file (docs/input.md §2): what `rubdyn import` makes of a
// NASTRAN deck. Reading the text back gives the same matrices.
#pragma once

#include <string>

#include "rubdyn/model/rotor_model.hpp"

namespace rubdyn {

/// The model as TOML: units, materials, nodes, spools (when they are not the default one of
/// every node), beams, rigid masses, scalar springs, supports, disks, fixed DOFs and damping.
/// `source` (a file name) goes in the first comment line. Throws ModelError naming an element
/// the file format has no table for (a shaft written from code, a point mass, a DMIG matrix, a
/// 6×6 mass that is not one rigid body's, a support coefficient off the blocks of
/// [[support]]).
std::string model_to_toml(const RotorModel& model, const std::string& source);

}  // namespace rubdyn
