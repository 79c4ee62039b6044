// Reads a rotor model from a TOML file (format: docs/input.md §2). Every problem is an InputError
// naming file, line, column and key.
#pragma once

#include <string>
#include <string_view>

#include "rubdyn/io/toml_reader.hpp"
#include "rubdyn/model/rotor_model.hpp"

namespace rubdyn {

RotorModel read_model_file(const std::string& path);
RotorModel read_model_string(std::string_view text, std::string source_name);
/// Reads a model from an already-open table (e.g. the [model] table of a study file).
RotorModel read_model(TableReader& root);
/// Reads a [damping] table (keys in docs/input.md §2.10); finishes it.
DampingSpec read_damping(TableReader& table);

}  // namespace rubdyn
