// Reads a sweep file (TOML) into a SweepDefinition (study/sweep.hpp): a base study and the
// parameters to vary — value lists or ranges combined as a grid or zipped, or Monte Carlo
// draws — with what to keep and plot. Keys:
// docs/input.md §4. Errors name file, line, column and key, as for studies.
#pragma once

#include <cstdint>
#include <optional>
#include <string>
#include <string_view>
#include <vector>

#include "rubdyn/study/sweep.hpp"

namespace rubdyn {

SweepDefinition read_sweep_file(const std::string& path);
SweepDefinition read_sweep_string(std::string_view text, std::string source_name);

/// True if the TOML file looks like a sweep (a top-level `study` string and [[parameter]]).
bool is_sweep_file(const std::string& path);

}  // namespace rubdyn
