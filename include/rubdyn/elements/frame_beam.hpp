// A straight beam of the non-rotating structure, in any orientation (NASTRAN's CBAR, CBEAM,
// CROD): axial bar, torsion and bending in two principal planes with their own second moments
// and shear flexibility. It does not spin: no gyroscopic terms. Its local frame is x along the
// axis from node a to node b, z = x × v / |x × v| for the orientation vector v, y = z × x;
// plane 1 bends in local x–y (I1), plane 2 in x–z (I2), as CBAR/CBEAM's planes.
#pragma once

#include <optional>

#include "rubdyn/elements/element.hpp"
#include "rubdyn/elements/material.hpp"

namespace rubdyn {

using Vector3 = Eigen::Vector3d;

struct BeamSection {
  double area = 0.0;              ///< A (length²)
  double i1 = 0.0;                ///< second moment for bending in plane 1 (length⁴)
  double i2 = 0.0;                ///< second moment for bending in plane 2 (length⁴)
  double torsion_constant = 0.0;  ///< J (length⁴); G J is the torsional rigidity
  /// Shear area factors K (shear area K A) of planes 1 and 2; std::nullopt: no shear
  /// deformation (Euler–Bernoulli in that plane).
  std::optional<double> shear_factor1;
  std::optional<double> shear_factor2;
  double nonstructural_mass = 0.0;  ///< mass per length added to ρ A (mass/length)
};

enum class BeamMass {
  Consistent,  ///< cubic bending and linear axial and torsion shape functions
  Lumped,      ///< half the translational mass at each end, no rotary inertia
};

struct BeamMassOptions {
  BeamMass kind = BeamMass::Consistent;
  /// Consistent mass only: the sections' rotary inertia ρ I (Timoshenko's beam).
  bool rotary_inertia = true;
  /// Consistent mass only: shape functions with the shear parameter φ (Timoshenko's); false
  /// gives the Euler–Bernoulli cubic whatever the shear flexibility (NASTRAN's coupled mass).
  bool shear_in_mass = true;
  /// Torsional inertia ρ (I1 + I2) per length (consistent or lumped by halves).
  bool torsional_inertia = true;
};

/// Rigid offsets of the beam's ends from its nodes (NASTRAN's CBAR/CBEAM W, in the global
/// frame, length unit): end = node + offset, joined to the node by a rigid arm.
struct BeamOffsets {
  Vector3 a = Vector3::Zero();
  Vector3 b = Vector3::Zero();
};

class FrameBeam final : public Element {
 public:
  /// Between nodes `node_a` and `node_b` at `position_a`, `position_b` (length unit, global
  /// frame); the beam runs between its ends, the positions plus `offsets`. Throws ModelError for
  /// coincident ends, an orientation vector along the axis, a negative section property or a
  /// non-positive modulus. `loss_factor`: the beam's own structural loss factor g_e ≥ 0
  /// (Element::loss_factor; NASTRAN's MAT1 GE).
  FrameBeam(Index node_a, Index node_b, const Vector3& position_a, const Vector3& position_b,
            const Vector3& orientation, BeamSection section, Material material,
            BeamMassOptions mass_options = {}, BeamOffsets offsets = {}, double loss_factor = 0.0);

  std::string_view kind() const override { return "beam"; }
  Matrix mass() const override;
  Matrix stiffness() const override;
  bool carries_structural_damping() const override { return true; }
  double loss_factor() const override { return loss_factor_; }

  double length() const { return length_; }
  const BeamSection& section() const { return section_; }
  const Material& material() const { return material_; }
  const BeamMassOptions& mass_options() const { return mass_options_; }
  const BeamOffsets& offsets() const { return offsets_; }
  /// Rows: the local x, y, z axes in global components.
  const Eigen::Matrix3d& local_axes() const { return axes_; }
  /// Local matrices on (u, r) of node a then node b in the local frame.
  Matrix local_stiffness() const;
  Matrix local_mass() const;

 private:
  Matrix to_global(const Matrix& local) const;

  double length_;
  Eigen::Matrix3d axes_;
  BeamSection section_;
  Material material_;
  BeamMassOptions mass_options_;
  BeamOffsets offsets_;
  double loss_factor_ = 0.0;
  double phi1_ = 0.0;  ///< shear parameters 12 E I / (K G A L²) of planes 1 and 2
  double phi2_ = 0.0;
};

}  // namespace rubdyn
