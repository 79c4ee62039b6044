#include "rubdyn/elements/timoshenko_shaft.hpp"

#include <fmt/format.h>
#include <array>
#include <numbers>

#include "rubdyn/core/error.hpp"

namespace rubdyn {
namespace {

using Matrix4 = Eigen::Matrix4d;

// Plane bending matrices on (w1, θ1, w2, θ2) with θ = dw/dz, shear parameter φ
// (Przemieniecki 1968; Friswell et al. 2010 eqs. 5.103-5.105).
Matrix4 plane_stiffness(double EI, double L, double phi) {
  const double c = EI / ((1.0 + phi) * L * L * L);
  Matrix4 k;
  k << 12, 6 * L, -12, 6 * L,                               //
      6 * L, (4 + phi) * L * L, -6 * L, (2 - phi) * L * L,  //
      -12, -6 * L, 12, -6 * L,                              //
      6 * L, (2 - phi) * L * L, -6 * L, (4 + phi) * L * L;
  return c * k;
}

Matrix4 plane_translational_mass(double rhoA, double L, double phi) {
  const double p2 = phi * phi;
  const double m1 = 13.0 / 35 + 7.0 / 10 * phi + p2 / 3;
  const double m2 = (11.0 / 210 + 11.0 / 120 * phi + p2 / 24) * L;
  const double m3 = 9.0 / 70 + 3.0 / 10 * phi + p2 / 6;
  const double m4 = (13.0 / 420 + 3.0 / 40 * phi + p2 / 24) * L;
  const double m5 = (1.0 / 105 + phi / 60 + p2 / 120) * L * L;
  const double m6 = (1.0 / 140 + phi / 60 + p2 / 120) * L * L;
  Matrix4 m;
  m << m1, m2, m3, -m4,  //
      m2, m5, m4, -m6,   //
      m3, m4, m1, -m2,   //
      -m4, -m6, -m2, m5;
  return rhoA * L / ((1 + phi) * (1 + phi)) * m;
}

// ∫ ρI N_θᵀ N_θ dz: rotary inertia of the cross-section rotation field.
Matrix4 plane_rotary_inertia(double rhoI, double L, double phi) {
  const double p2 = phi * phi;
  const double r1 = 6.0 / 5;
  const double r2 = (1.0 / 10 - phi / 2) * L;
  const double r3 = (2.0 / 15 + phi / 6 + p2 / 3) * L * L;
  const double r4 = (-1.0 / 30 - phi / 6 + p2 / 6) * L * L;
  Matrix4 m;
  m << r1, r2, -r1, r2,   //
      r2, r3, -r2, r4,    //
      -r1, -r2, r1, -r2,  //
      r2, r4, -r2, r3;
  return rhoI / (L * (1 + phi) * (1 + phi)) * m;
}

// Local DOF indices of the two bending planes. In the x–z plane θ = ry = dux/dz; in the y–z
// plane the same shape functions act on θ = −rx = duy/dz, hence the sign vector.
constexpr std::array<int, 4> kXPlane = {0, 4, 6, 10};  // ux1, ry1, ux2, ry2
constexpr std::array<int, 4> kYPlane = {1, 3, 7, 9};   // uy1, rx1, uy2, rx2
constexpr std::array<double, 4> kYSign = {1, -1, 1, -1};

void add_plane(Matrix& target, const std::array<int, 4>& rows, const std::array<double, 4>& rs,
               const std::array<int, 4>& cols, const std::array<double, 4>& cs, const Matrix4& m) {
  for (int i = 0; i < 4; ++i)
    for (int j = 0; j < 4; ++j) target(rows[i], cols[j]) += rs[i] * cs[j] * m(i, j);
}

constexpr std::array<double, 4> kPlus = {1, 1, 1, 1};

void add_rod(Matrix& target, int dof_a, int dof_b, double k11) {
  target(dof_a, dof_a) += k11;
  target(dof_b, dof_b) += k11;
  target(dof_a, dof_b) -= k11;
  target(dof_b, dof_a) -= k11;
}

void add_consistent_rod_mass(Matrix& target, int dof_a, int dof_b, double total) {
  target(dof_a, dof_a) += total / 3.0;
  target(dof_b, dof_b) += total / 3.0;
  target(dof_a, dof_b) += total / 6.0;
  target(dof_b, dof_a) += total / 6.0;
}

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
                                 bool rotary_inertia)
    : Element({node_a, node_b}),
      length_(length),
      section_(section),
      material_(std::move(material)),
      phi_(0.0),
      rotary_inertia_(rotary_inertia) {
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
