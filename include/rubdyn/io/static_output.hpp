// Serialises a static deflection: one CSV row per node with its position and its six
// displacements and rotations, units in the column names.
#pragma once

#include <string>

#include "rubdyn/model/rotor_model.hpp"

namespace rubdyn {

/// "node,z_<len>,ux_<len>,…,rz_rad" then one row per node of `model`; `q` is the full DOF vector
/// (static_deflection). Throws ModelError if `q` does not have the model's DOF count.
std::string static_csv(const RotorModel& model, const Vector& q);

}  // namespace rubdyn
