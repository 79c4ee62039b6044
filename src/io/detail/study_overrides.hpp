// Sets a number at a key path of a parsed TOML tree: how a parameter sweep varies one input of a
// study before the strict study reader reads it.
//
// Path syntax: study/key_path.hpp (`interaction[1].friction_values[3]` reaches list entries too).
#pragma once

#include <string>
#include <string_view>

#include "rubdyn/study/key_path.hpp"

namespace toml {
inline namespace v3 {
class table;
}  // namespace v3
}  // namespace toml

namespace rubdyn {

/// Sets `value` at `path` in `root`. Every table on the way must exist and every array index must
/// be in range; the last key may be new (the strict study reader then rejects it if the table has
/// no such key). The value is stored as a TOML integer when it is integral (number keys accept
/// integers, integer keys need them), otherwise as a float; a value already in the tree is
/// assigned in place, so it keeps its source position for the reader's messages.
/// Returns the path with every array index written out (`interaction[1].stiffness`), the form
/// the study reader uses in its errors. Throws InputError whose key is the path.
std::string set_number_at_path(toml::table& root, std::string_view path, double value);

}  // namespace rubdyn
