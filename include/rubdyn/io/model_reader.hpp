// Reads a rotor model from a TOML file (format: docs/input.md §2). Every problem is an InputError
// naming file, line, column and key.
#pragma once

#include <string>
#include <string_view>

#include "rubdyn/core/error.hpp"  // InputError
#include "rubdyn/model/rotor_model.hpp"

namespace rubdyn {

RotorModel read_model_file(const std::string& path);
RotorModel read_model_string(std::string_view text, std::string source_name);

}  // namespace rubdyn
