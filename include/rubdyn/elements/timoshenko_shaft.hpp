// Timoshenko beam element for a hollow or solid circular shaft along z: bending in both lateral
// planes with shear deformation and rotary inertia, gyroscopic terms, axial bar and torsion.
// Matrices follow Nelson (1980) / Friswell et al. (2010) §5.4, derived in docs/theory.md §2.4.
#pragma once

#include <optional>

#include "rubdyn/elements/element.hpp"
#include "rubdyn/elements/material.hpp"

namespace rubdyn {

struct ShaftSection {
  double outer_diameter = 0.0;  ///< length unit
  double inner_diameter = 0.0;  ///< length unit; 0 for a solid shaft

  double area() const;                                           ///< A (length²)
  double second_moment() const;                                  ///< I about a diameter (length⁴)
  double polar_moment() const { return 2.0 * second_moment(); }  ///< J (length⁴)
};

/// Cowper's shear coefficient of a hollow circular section (Cowper 1966):
/// κ = 6(1+ν)(1+r²)² / [(7+6ν)(1+r²)² + (20+12ν) r²], r = ID/OD.
double cowper_shear_coefficient(const ShaftSection& section, double poisson_ratio);

/// Damping of one shaft element of its own, beyond the model's [damping] (docs/theory.md §3.5):
/// Rayleigh C_e = α M_e + β K_e, and a structural loss factor g_e that adds (g_e / ω_ref) K_e.
struct ShaftDamping {
  double alpha = 0.0;        ///< 1/s
  double beta = 0.0;         ///< s
  double loss_factor = 0.0;  ///< g_e
};

class TimoshenkoShaft final : public Element {
 public:
  /// `shear_coefficient` κ; std::nullopt gives the Euler–Bernoulli element (no shear).
  /// `rotary_inertia` false drops the sections' rotary inertia from M (the classical
  /// Euler–Bernoulli beam); the gyroscopic matrix is kept either way. Throws ModelError for a
  /// negative or non-finite damping coefficient.
  TimoshenkoShaft(Index node_a, Index node_b, double length, ShaftSection section,
                  Material material, std::optional<double> shear_coefficient,
                  bool rotary_inertia = true, ShaftDamping damping = {});

  std::string_view kind() const override { return "shaft"; }
  Matrix mass() const override;
  Matrix stiffness() const override;
  Matrix damping() const override;  ///< α M_e + β K_e (zero without element damping)
  Matrix gyroscopic() const override;
  bool spins() const override { return true; }
  bool carries_structural_damping() const override { return true; }
  double loss_factor() const override { return damping_.loss_factor; }
  const ShaftDamping& own_damping() const { return damping_; }

  double length() const { return length_; }
  const ShaftSection& section() const { return section_; }
  const Material& material() const { return material_; }
  /// Shear parameter φ = 12 E I / (κ G A L²); 0 without shear.
  double shear_parameter() const { return phi_; }

 private:
  double length_;
  ShaftSection section_;
  Material material_;
  double phi_;
  bool rotary_inertia_;
  ShaftDamping damping_;
};

}  // namespace rubdyn
