// Loads the reference cases of tests/data/reference_cases (copied from shared/data) and builds
// rotor models from them.
#pragma once

#include <nlohmann/json.hpp>
#include <string>

#include "rubdyn/model/rotor_model.hpp"

namespace rubdyn::test {

nlohmann::json load_reference_case(const std::string& file_name);

/// The Friswell et al. (2010) §5.9 two-disk rotor of a friswell_5_9_*.json case, SI units,
/// bearings as the case gives them (translational only). `elements_per_segment` subdivides each
/// of the six shaft elements (1 = the book's mesh).
RotorModel friswell_rotor(const nlohmann::json& reference, int elements_per_segment = 1);

}  // namespace rubdyn::test
