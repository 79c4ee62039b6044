// Key paths name one number of a study, as in its TOML file: keys joined by dots (`damping.g`,
// `speed.rpm`) and an entry of an array by its index counted from 1, as in the readers' error
// messages (`interaction[2].stiffness`, `speed.rpm[3]`). `interaction.stiffness` may leave out
// the index when the array has exactly one entry. Keys are bare TOML keys (letters, digits, '_'
// and '-'). Sweeps vary studies by key path (study_parameters.hpp for a Study in code).
#pragma once

#include <optional>
#include <string>
#include <string_view>
#include <vector>

namespace rubdyn {

struct KeyPathStep {
  std::string key;
  std::optional<int> index;  ///< 1-based array index, if given
};

/// Splits a key path into its steps; throws InputError (key: the path) if it is not of the syntax
/// above.
std::vector<KeyPathStep> parse_key_path(std::string_view path);

}  // namespace rubdyn
