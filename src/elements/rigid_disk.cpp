#include "rubdyn/elements/rigid_disk.hpp"

#include <fmt/format.h>
#include <cmath>
#include <numbers>

#include "rubdyn/core/error.hpp"

namespace rubdyn {

DiskProperties disk_from_geometry(double density, double width, double outer_diameter,
                                  double inner_diameter) {
  const bool finite = std::isfinite(density) && std::isfinite(width) &&
                      std::isfinite(outer_diameter) && std::isfinite(inner_diameter);
  if (!finite || !(width > 0) || !(inner_diameter >= 0) || !(outer_diameter > inner_diameter) ||
      !(density >= 0))
    throw ModelError(fmt::format(
        "disk from geometry: expected width > 0, 0 <= inner diameter < outer diameter and "
        "density >= 0, got width {}, diameters {} and {}, density {}",
        width, inner_diameter, outer_diameter, density));
  const double D2 = outer_diameter * outer_diameter, d2 = inner_diameter * inner_diameter;
  DiskProperties p;
  p.mass = density * std::numbers::pi * width * (D2 - d2) / 4.0;
  p.polar_inertia = p.mass * (D2 + d2) / 8.0;
  p.diametral_inertia = p.polar_inertia / 2.0 + p.mass * width * width / 12.0;
  return p;
}

RigidDisk::RigidDisk(Index node, DiskProperties properties)
    : Element({node}), properties_(properties) {}

Matrix RigidDisk::mass() const {
  Matrix m = zero();
  m(0, 0) = m(1, 1) = m(2, 2) = properties_.mass;
  m(3, 3) = m(4, 4) = properties_.diametral_inertia;
  m(5, 5) = properties_.polar_inertia;  // torsional inertia about the spin axis
  return m;
}

Matrix RigidDisk::gyroscopic() const {
  Matrix g = zero();
  g(3, 4) = properties_.polar_inertia;
  g(4, 3) = -properties_.polar_inertia;
  return g;
}

}  // namespace rubdyn
