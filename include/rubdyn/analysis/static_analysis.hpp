// Static deflection K q = f under gravity and given nodal loads.
#pragma once

#include <Eigen/Core>

#include "rubdyn/analysis/linear_system.hpp"
#include "rubdyn/model/rotor_model.hpp"

namespace rubdyn {

/// Body force of a uniform acceleration field (length/s², e.g. (0, −g, 0)): f = M a, exact for a
/// consistent mass matrix because the shape functions contain rigid translation.
Vector gravity_load(const LinearRotorSystem& system, const Eigen::Vector3d& acceleration);

/// Solves K q = f block by block (LinearRotorSystem::blocks); a block without load stays at
/// q = 0 even if nothing restrains it (free axial or torsional motion). Throws ModelError naming
/// a DOF if a loaded block is not restrained.
Vector static_deflection(const RotorModel& model, const LinearRotorSystem& system,
                         const Vector& load);

}  // namespace rubdyn
