// Writes a model as a TOML model file (docs/input.md §2): what `rubdyn import` makes of a
// NASTRAN deck. Reading the text back gives the same matrices.
#pragma once

#include <string>

#include "rubdyn/model/rotor_model.hpp"

namespace rubdyn {

/// The model as TOML: units, materials, nodes, spools (when they are not the default one of
/// every node), beams, rigid masses, scalar springs, supports, disks, fixed DOFs and damping.
/// `source` (a file name) goes in the first comment line. Throws ModelError naming an element
/// the file format has no table for (a shaft written from code, a point mass, a 6×6 mass that
/// is not one rigid body's, a support coefficient off the blocks of [[support]]), and for a
/// matrix element, which needs model_to_toml_files.
std::string model_to_toml(const RotorModel& model, const std::string& source);

/// A model file and the bulk data beside it.
struct ModelText {
  std::string toml;
  /// The DMIGs of the model's matrix elements (a deck's DMIG, a condensed a-set, skew springs),
  /// which `toml`'s [[superelement]] tables name; empty when there are none.
  std::string matrices;
};

/// The same, a matrix element written as a [[superelement]] whose DMIGs (K<n>, M<n>, B<n>, the
/// components global) are in `matrices`, to be written to `matrices_file` (the name the tables
/// give: relative to the model file's folder).
ModelText model_to_toml_files(const RotorModel& model, const std::string& source,
                              const std::string& matrices_file);

}  // namespace rubdyn
