// Isotropic linear-elastic material in the model's consistent units.
#pragma once

#include <string>

namespace rubdyn {

struct Material {
  std::string name;
  double youngs_modulus = 0.0;  ///< E (force/length²)
  double shear_modulus = 0.0;   ///< G (force/length²)
  double density = 0.0;         ///< ρ (mass/length³, e.g. lbf·s²/in⁴ or kg/m³)

  /// Poisson's ratio ν = E/(2G) − 1.
  double poisson_ratio() const { return youngs_modulus / (2.0 * shear_modulus) - 1.0; }
};

}  // namespace rubdyn
