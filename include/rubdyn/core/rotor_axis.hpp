// The global axis a model's rotor runs along, and the change of frame it implies.
//
// A model works inside in its rotor frame, whose z axis is the rotor axis: shafts, disks,
// bearings and rubs are written once, for a rotor along z. The rotor frame's x, y and z are
// global axes taken in cyclic order, so that the frame stays right-handed and no sign changes:
// for a rotor along global x they are the global (y, z, x), along y the global (z, x, y), along z
// the global frame itself. Everything a user gives or reads (positions, directions, DOF names,
// loads, results) is in the global frame; the change happens at input and output only.
#pragma once

#include <Eigen/Core>
#include <optional>
#include <string_view>

#include "rubdyn/core/types.hpp"

namespace rubdyn {

enum class RotorAxis { X, Y, Z };

/// "x", "y" or "z".
constexpr std::string_view to_string(RotorAxis a) {
  return a == RotorAxis::X ? "x" : a == RotorAxis::Y ? "y" : "z";
}

/// "x", "y" or "z" as an axis; nothing for anything else.
constexpr std::optional<RotorAxis> parse_rotor_axis(std::string_view s) {
  if (s == "x") return RotorAxis::X;
  if (s == "y") return RotorAxis::Y;
  if (s == "z") return RotorAxis::Z;
  return std::nullopt;
}

/// The global axis (0 x, 1 y, 2 z) that rotor-frame axis `model_axis` is.
constexpr int global_axis(RotorAxis a, int model_axis) {
  const int shift = a == RotorAxis::X ? 1 : a == RotorAxis::Y ? 2 : 0;
  return (model_axis + shift) % 3;
}

/// The rotor-frame axis that global axis `axis` is.
constexpr int model_axis(RotorAxis a, int axis) {
  const int shift = a == RotorAxis::X ? 1 : a == RotorAxis::Y ? 2 : 0;
  return (axis + 3 - shift) % 3;
}

/// The global DOF kind of rotor-frame DOF kind `d` (translations and rotations alike).
constexpr Dof global_dof_kind(RotorAxis a, Dof d) {
  const int i = static_cast<int>(d);
  return static_cast<Dof>(i / 3 * 3 + global_axis(a, i % 3));
}

/// The rotor-frame DOF kind of global DOF kind `d`.
constexpr Dof model_dof_kind(RotorAxis a, Dof d) {
  const int i = static_cast<int>(d);
  return static_cast<Dof>(i / 3 * 3 + model_axis(a, i % 3));
}

/// The global name ("ux" … "rz") of rotor-frame DOF kind `d`.
constexpr std::string_view global_dof_name(RotorAxis a, Dof d) {
  return dof_name(global_dof_kind(a, d));
}

/// The columns of `m`, 6 a node in the rotor frame's order (ux … rz), in the global frame's: a
/// history of DOFs or of loads as a user reads it (real or complex).
template <class Derived>
typename Derived::PlainObject global_dof_columns(RotorAxis a, const Eigen::MatrixBase<Derived>& m) {
  typename Derived::PlainObject out(m.rows(), m.cols());
  for (Index c = 0; c < m.cols(); ++c)
    out.col(c / kDofsPerNode * kDofsPerNode +
            static_cast<Index>(global_dof_kind(a, static_cast<Dof>(c % kDofsPerNode)))) = m.col(c);
  return out;
}

/// R with global = R · rotor-frame, for vectors and (as R A Rᵀ) tensors.
inline Eigen::Matrix3d rotor_to_global(RotorAxis a) {
  Eigen::Matrix3d r = Eigen::Matrix3d::Zero();
  for (int k = 0; k < 3; ++k) r(global_axis(a, k), k) = 1.0;
  return r;
}

/// A rotor-frame vector in the global frame.
inline Eigen::Vector3d to_global(RotorAxis a, const Eigen::Vector3d& v) {
  return rotor_to_global(a) * v;
}

/// A global vector in the rotor frame.
inline Eigen::Vector3d to_rotor_frame(RotorAxis a, const Eigen::Vector3d& v) {
  return rotor_to_global(a).transpose() * v;
}

}  // namespace rubdyn
