// Reads a study file (TOML) into a Study (study/study.hpp): a model (inline or by path), the
// speed profile, loads, interaction elements and the transient settings. Keys: docs/input.md §3.
// Errors name file, line, column, key.
#pragma once

#include <string>
#include <string_view>

#include "rubdyn/study/study.hpp"

namespace rubdyn {

Study read_study_file(const std::string& path);
Study read_study_string(std::string_view text, std::string source_name);

/// True if the TOML file looks like a study (has a [model] or [transient] table), false for a
/// model file; used by `rubdyn check`.
bool is_study_file(const std::string& path);

}  // namespace rubdyn
