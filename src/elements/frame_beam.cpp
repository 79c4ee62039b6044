#include "rubdyn/elements/frame_beam.hpp"

#include <fmt/format.h>
#include <array>
#include <cmath>

#include <Eigen/Geometry>

#include "beam_matrices.hpp"
#include "rubdyn/core/error.hpp"

namespace rubdyn {
namespace {

using beam::add_consistent_rod_mass;
using beam::add_plane;
using beam::add_rod;
using beam::kPlus;
using beam::Matrix4;

// Local DOFs of the bending planes. Plane 1 moves along y with θz = dv/dx; plane 2 along z with
// θy = −dw/dx, hence its sign vector.
constexpr std::array<int, 4> kPlane1 = {1, 5, 7, 11};  // uy1, rz1, uy2, rz2
constexpr std::array<int, 4> kPlane2 = {2, 4, 8, 10};  // uz1, ry1, uz2, ry2
constexpr std::array<double, 4> kPlane2Sign = {1, -1, 1, -1};

double shear_parameter(double E, double I, double G, double A, double L,
                       const std::optional<double>& factor) {
  if (!factor || I == 0.0) return 0.0;
  return 12.0 * E * I / (*factor * G * A * L * L);
}

}  // namespace

FrameBeam::FrameBeam(Index node_a, Index node_b, const Vector3& position_a,
                     const Vector3& position_b, const Vector3& orientation, BeamSection section,
                     Material material, BeamMassOptions mass_options, BeamOffsets offsets,
                     double loss_factor)
    : Element({node_a, node_b}),
      length_((position_b + offsets.b - position_a - offsets.a).norm()),
      section_(section),
      material_(std::move(material)),
      mass_options_(mass_options),
      offsets_(offsets),
      loss_factor_(loss_factor) {
  if (!(loss_factor_ >= 0) || !std::isfinite(loss_factor_))
    throw ModelError(
        fmt::format("beam element: its loss factor must be >= 0, got {}", loss_factor_));
  if (!offsets_.a.allFinite() || !offsets_.b.allFinite())
    throw ModelError("beam element: its offsets must be finite");
  if (!(length_ > 0) || !std::isfinite(length_))
    throw ModelError(
        fmt::format("beam element: its ends must be apart, got a length of {}", length_));
  const Vector3 x = (position_b + offsets_.b - position_a - offsets_.a) / length_;
  const Vector3 normal = x.cross(orientation);
  // v within 1e-9 rad of the axis leaves the bending planes undefined.
  if (!(normal.norm() > 1e-9 * orientation.norm()))
    throw ModelError(fmt::format(
        "beam element: the orientation vector ({}, {}, {}) is along the beam's axis; it must "
        "point away from it to define the bending planes",
        orientation.x(), orientation.y(), orientation.z()));
  const Vector3 z = normal.normalized();
  axes_.row(0) = x;
  axes_.row(1) = z.cross(x);
  axes_.row(2) = z;
  const BeamSection& s = section_;
  if (!(s.area >= 0 && s.i1 >= 0 && s.i2 >= 0 && s.torsion_constant >= 0 &&
        s.nonstructural_mass >= 0))
    throw ModelError(fmt::format(
        "beam element: expected A, I1, I2, J and the nonstructural mass >= 0, got {}, {}, {}, {}, "
        "{}",
        s.area, s.i1, s.i2, s.torsion_constant, s.nonstructural_mass));
  for (const auto& k : {s.shear_factor1, s.shear_factor2})
    if (k && !(*k > 0))
      throw ModelError(fmt::format("beam element: a shear area factor must be > 0, got {}", *k));
  if (!(material_.youngs_modulus >= 0 && material_.shear_modulus >= 0 && material_.density >= 0))
    throw ModelError("beam element: expected E, G and the density >= 0");
  const bool shear = (s.shear_factor1 && s.i1 > 0) || (s.shear_factor2 && s.i2 > 0);
  if (shear && !(material_.shear_modulus > 0 && s.area > 0))
    throw ModelError("beam element: shear flexibility needs G > 0 and A > 0");
  const double E = material_.youngs_modulus, G = material_.shear_modulus;
  phi1_ = shear_parameter(E, s.i1, G, s.area, length_, s.shear_factor1);
  phi2_ = shear_parameter(E, s.i2, G, s.area, length_, s.shear_factor2);
}

Matrix FrameBeam::local_stiffness() const {
  Matrix k = zero();
  const double E = material_.youngs_modulus, L = length_;
  add_plane(k, kPlane1, kPlus, kPlane1, kPlus, beam::plane_stiffness(E * section_.i1, L, phi1_));
  add_plane(k, kPlane2, kPlane2Sign, kPlane2, kPlane2Sign,
            beam::plane_stiffness(E * section_.i2, L, phi2_));
  add_rod(k, 0, 6, E * section_.area / L);
  add_rod(k, 3, 9, material_.shear_modulus * section_.torsion_constant / L);
  return k;
}

Matrix FrameBeam::local_mass() const {
  Matrix m = zero();
  const double L = length_, rho = material_.density;
  const double per_length = rho * section_.area + section_.nonstructural_mass;
  const double torsion = mass_options_.torsional_inertia ? rho * (section_.i1 + section_.i2) : 0.0;
  if (mass_options_.kind == BeamMass::Lumped) {
    for (int d = 0; d < 3; ++d) {
      m(d, d) = m(6 + d, 6 + d) = per_length * L / 2.0;
    }
    m(3, 3) = m(9, 9) = torsion * L / 2.0;
    return m;
  }
  const auto plane = [&](double I, double phi) {
    const double p = mass_options_.shear_in_mass ? phi : 0.0;
    Matrix4 mb = beam::plane_translational_mass(per_length, L, p);
    if (mass_options_.rotary_inertia) mb += beam::plane_rotary_inertia(rho * I, L, p);
    return mb;
  };
  // A plane without bending stiffness (a rod) carries its mass on the translations alone, with
  // the bar's linear shape: cubic shapes would put mass on rotations nothing resists.
  if (section_.i1 > 0)
    add_plane(m, kPlane1, kPlus, kPlane1, kPlus, plane(section_.i1, phi1_));
  else
    add_consistent_rod_mass(m, 1, 7, per_length * L);
  if (section_.i2 > 0)
    add_plane(m, kPlane2, kPlane2Sign, kPlane2, kPlane2Sign, plane(section_.i2, phi2_));
  else
    add_consistent_rod_mass(m, 2, 8, per_length * L);
  add_consistent_rod_mass(m, 0, 6, per_length * L);
  add_consistent_rod_mass(m, 3, 9, torsion * L);
  return m;
}

Matrix FrameBeam::to_global(const Matrix& local) const {
  // u_local = R u_end on each of the four 3-vectors (translations and rotations per end), and
  // an end moves with its node through the rigid arm: u_end = u_node + θ × w = u_node − S(w) θ.
  Matrix t = Matrix::Zero(12, 12);
  for (int b = 0; b < 4; ++b) t.block<3, 3>(3 * b, 3 * b) = axes_;
  const auto arm = [](const Vector3& w) {
    Eigen::Matrix3d s;
    s << 0, -w.z(), w.y(), w.z(), 0, -w.x(), -w.y(), w.x(), 0;
    return s;
  };
  t.block<3, 3>(0, 3) = -axes_ * arm(offsets_.a);
  t.block<3, 3>(6, 9) = -axes_ * arm(offsets_.b);
  return t.transpose() * local * t;
}

Matrix FrameBeam::stiffness() const { return to_global(local_stiffness()); }
Matrix FrameBeam::mass() const { return to_global(local_mass()); }

}  // namespace rubdyn
