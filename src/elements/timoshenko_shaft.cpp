#include "rubdyn/elements/timoshenko_shaft.hpp"

#include <fmt/format.h>
#include <array>
#include <cmath>
#include <numbers>

#include "beam_matrices.hpp"
#include "rubdyn/core/error.hpp"

namespace rubdyn {
namespace {

// Local DOF indices of the two bending planes. In the x–z plane θ = ry = dux/dz; in the y–z
// plane the same shape functions act on θ = −rx = duy/dz, hence the sign vector.
constexpr std::array<int, 4> kXPlane = {0, 4, 6, 10};  // ux1, ry1, ux2, ry2
constexpr std::array<int, 4> kYPlane = {1, 3, 7, 9};   // uy1, rx1, uy2, rx2
constexpr std::array<double, 4> kYSign = {1, -1, 1, -1};

using beam::add_consistent_rod_mass;
using beam::add_plane;
using beam::add_rod;
using beam::kPlus;
using beam::Matrix4;
using beam::plane_rotary_inertia;
using beam::plane_stiffness;
using beam::plane_translational_mass;

}  // namespace

double ShaftSection::area() const {
  return std::numbers::pi / 4.0 *
         (outer_diameter * outer_diameter - inner_diameter * inner_diameter);
}

double ShaftSection::second_moment() const {
  const double o2 = outer_diameter * outer_diameter;
  const double i2 = inner_diameter * inner_diameter;
  return std::numbers::pi / 64.0 * (o2 * o2 - i2 * i2);
}

double cowper_shear_coefficient(const ShaftSection& section, double nu) {
  const double r = section.inner_diameter / section.outer_diameter;
  const double s = (1 + r * r) * (1 + r * r);
  return 6 * (1 + nu) * s / ((7 + 6 * nu) * s + (20 + 12 * nu) * r * r);
}

TimoshenkoShaft::TimoshenkoShaft(Index node_a, Index node_b, double length, ShaftSection section,
                                 Material material, std::optional<double> shear_coefficient,
                                 bool rotary_inertia, ShaftDamping damping)
    : Element({node_a, node_b}),
      length_(length),
      section_(section),
      material_(std::move(material)),
      phi_(0.0),
      rotary_inertia_(rotary_inertia),
      damping_(damping) {
  for (const auto& [name, value] :
       {std::pair{"alpha", damping_.alpha}, std::pair{"beta", damping_.beta},
        std::pair{"loss factor", damping_.loss_factor}})
    if (!(value >= 0) || !std::isfinite(value))
      throw ModelError(fmt::format(
          "shaft element: the damping's {} must be finite and >= 0, got {}", name, value));
  // Always checked: a model built in code (or from Python) reaches here without a reader.
  if (!(length_ > 0))
    throw ModelError(fmt::format("shaft element: the length must be > 0, got {}", length_));
  if (!(section_.outer_diameter > section_.inner_diameter && section_.inner_diameter >= 0))
    throw ModelError(
        fmt::format("shaft element: expected outer diameter > inner diameter >= 0, got {} and {}",
                    section_.outer_diameter, section_.inner_diameter));
  if (shear_coefficient) {
    phi_ = 12.0 * material_.youngs_modulus * section_.second_moment() /
           (*shear_coefficient * material_.shear_modulus * section_.area() * length_ * length_);
  }
}

Matrix TimoshenkoShaft::stiffness() const {
  Matrix k = zero();
  const double E = material_.youngs_modulus;
  const Matrix4 kb = plane_stiffness(E * section_.second_moment(), length_, phi_);
  add_plane(k, kXPlane, kPlus, kXPlane, kPlus, kb);
  add_plane(k, kYPlane, kYSign, kYPlane, kYSign, kb);
  add_rod(k, 2, 8, E * section_.area() / length_);
  add_rod(k, 5, 11, material_.shear_modulus * section_.polar_moment() / length_);
  return k;
}

Matrix TimoshenkoShaft::damping() const {
  if (damping_.alpha == 0 && damping_.beta == 0) return zero();
  return damping_.alpha * mass() + damping_.beta * stiffness();
}

Matrix TimoshenkoShaft::mass() const {
  Matrix m = zero();
  const double rho = material_.density;
  Matrix4 mb = plane_translational_mass(rho * section_.area(), length_, phi_);
  if (rotary_inertia_) mb += plane_rotary_inertia(rho * section_.second_moment(), length_, phi_);
  add_plane(m, kXPlane, kPlus, kXPlane, kPlus, mb);
  add_plane(m, kYPlane, kYSign, kYPlane, kYSign, mb);
  add_consistent_rod_mass(m, 2, 8, rho * section_.area() * length_);
  add_consistent_rod_mass(m, 5, 11, rho * section_.polar_moment() * length_);
  return m;
}

Matrix TimoshenkoShaft::gyroscopic() const {
  // A slice has angular momentum ρJ Ω (ry, −rx) per unit length (docs/theory.md §2.2), so
  // G = ∫ ρJ (N_rxᵀ N_ry − N_ryᵀ N_rx) dz with rx = −N_θ T a_y, ry = N_θ a_x and
  // ρJ = 2ρI: G_xy = 2 R T, G_yx = −2 T R, with R the plane rotary inertia matrix.
  Matrix g = zero();
  const Matrix4 r2 =
      2.0 * plane_rotary_inertia(material_.density * section_.second_moment(), length_, phi_);
  add_plane(g, kXPlane, kPlus, kYPlane, kYSign, r2);
  add_plane(g, kYPlane, kYSign, kXPlane, kPlus, -r2);
  return g;
}

}  // namespace rubdyn
