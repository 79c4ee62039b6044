// Which damping model a rotor uses (docs/theory.md §3). The matrices are formed by
// analysis/linear_system.hpp, because two of the models need the undamped modes.
#pragma once

#include <optional>
#include <variant>

namespace rubdyn {

struct NoDamping {};

/// C = (g / ω_ref) K_shaft; ω_ref defaults to the first bending natural frequency at rest.
struct StructuralDamping {
  double g = 0.0;                             ///< loss factor ("5 % structural" is g = 0.05)
  std::optional<double> reference_frequency;  ///< ω_ref in rad/s
};

/// The same ratio ζ on every undamped elastic mode at rest: C = M Φ diag(2 ζ ω) Φᵀ M.
struct ModalDamping {
  double zeta = 0.0;
};

/// C = α M + β K.
struct RayleighDamping {
  double alpha = 0.0;  ///< 1/s
  double beta = 0.0;   ///< s
};

using DampingSpec = std::variant<NoDamping, StructuralDamping, ModalDamping, RayleighDamping>;

}  // namespace rubdyn
