// The model reader on already-open tables, for the study reader (a study file's [model] and
// [damping] tables). Private to the io library, like the TableReader it takes.
#pragma once

#include "io/detail/toml_reader.hpp"
#include "rubdyn/model/rotor_model.hpp"

namespace rubdyn {

/// Reads a model from an already-open table (e.g. the [model] table of a study file).
RotorModel read_model(TableReader& root);
/// Reads a [damping] table (keys in docs/input.md §2.10); finishes it.
DampingSpec read_damping(TableReader& table);

}  // namespace rubdyn
