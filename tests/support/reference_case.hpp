// Loads the reference cases of tests/data/reference_cases (closed forms and published cases, each
// naming its source) and builds rotor models from them.
#pragma once

#include <nlohmann/json.hpp>
#include <string>

#include "rubdyn/model/rotor_model.hpp"
#include "rubdyn/validation/reference_models.hpp"

namespace rubdyn::test {

nlohmann::json load_reference_case(const std::string& file_name);

/// The Friswell rotor is the validation library's (reference_models.hpp).
using validation::friswell_rotor;

}  // namespace rubdyn::test
