// Rigid disk lumped at a node: mass m, polar inertia Ip, diametral inertia Id, and its
// gyroscopic terms Id r̈x + Ip Ω ṙy + Ip Ω̇ ry = Mx, Id r̈y − Ip Ω ṙx − Ip Ω̇ rx = My
// (theory.md §2.2).
#pragma once

#include "rubdyn/elements/element.hpp"

namespace rubdyn {

struct DiskProperties {
  double mass = 0.0;               ///< m (mass unit)
  double polar_inertia = 0.0;      ///< Ip about z (mass·length²)
  double diametral_inertia = 0.0;  ///< Id about a diameter (mass·length²)
};

/// A uniform annular disk of `width` along the axis (thickness) and diameters `inner_diameter`
/// < `outer_diameter` (length unit), of `density` (mass/length³), as ROSS's
/// DiskElement.from_geometry: m = ρ π w (D² − d²) / 4, Ip = m (D² + d²) / 8,
/// Id = Ip / 2 + m w² / 12 (about a diameter through its centre). Throws ModelError unless
/// width > 0, 0 <= d < D and density >= 0, all finite.
DiskProperties disk_from_geometry(double density, double width, double outer_diameter,
                                  double inner_diameter);

class RigidDisk final : public Element {
 public:
  RigidDisk(Index node, DiskProperties properties);

  std::string_view kind() const override { return "disk"; }
  Matrix mass() const override;
  Matrix gyroscopic() const override;
  bool spins() const override { return true; }
  const DiskProperties& properties() const { return properties_; }

 private:
  DiskProperties properties_;
};

}  // namespace rubdyn
