// The direction a model's rotor runs in, and the change of frame it implies.
//
// A model works inside in its rotor frame, whose z axis is the rotor axis: shafts, disks,
// bearings and rubs are written once, for a rotor along z. Everything a user gives or reads
// (positions, directions, loads, results) is in the global frame; the change happens at input and
// output only.
//
// Along a global axis the rotor frame is aligned: its x, y and z are global axes taken in cyclic
// order, so that it stays right-handed and no sign changes (for a rotor along global x they are
// the global (y, z, x), along y the global (z, x, y), along z the global frame itself). Each of its
// DOFs is then a global DOF and keeps the global name. Along any other direction the frame is
// skew: its z' is the axis, its x' the global axis the nearest aligned frame takes as x, made
// normal to z', and y' = z' × x'. A DOF of a skew frame is no global DOF; it is named in the
// rotor frame, with a prime (ux' … rz').
#pragma once

#include <Eigen/Core>
#include <optional>
#include <stdexcept>
#include <string>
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

/// How far from a global axis (its share of the direction's length) a rotor axis is still along
/// it: a deck's positions carry 8 or 16 digits.
inline constexpr double kAlignedTolerance = 1e-9;

class RotorFrame {
 public:
  /// The aligned frame of a rotor along global axis `a`.
  RotorFrame(
      RotorAxis a = RotorAxis::Z);  // NOLINT(google-explicit-constructor): an axis is a frame
  /// The frame of a rotor turning about `direction` (global, any length): the aligned one when it
  /// points along +x, +y or +z (its other components within kAlignedTolerance of its length),
  /// else a skew one. Nothing for a zero or non-finite direction.
  static std::optional<RotorFrame> along(const Eigen::Vector3d& direction);

  /// R, with global = R · rotor frame, for vectors and (as R A Rᵀ) tensors; its columns are the
  /// rotor frame's axes in the global frame.
  const Eigen::Matrix3d& rotation() const { return r_; }
  /// The rotor axis (the rotor frame's z) as a global unit vector.
  Eigen::Vector3d axis() const { return r_.col(2); }
  /// The global axis the rotor runs along, when the frame is aligned; nothing when it is skew.
  std::optional<RotorAxis> aligned() const { return aligned_; }
  bool is_skew() const { return !aligned_; }

  /// A rotor-frame vector in the global frame, and back.
  Eigen::Vector3d to_global(const Eigen::Vector3d& v) const { return r_ * v; }
  Eigen::Vector3d to_rotor_frame(const Eigen::Vector3d& v) const { return r_.transpose() * v; }

  /// The rotor axis as a user gives it: "x", "y" or "z" when aligned, else its global direction
  /// "[0.99863, 0.052336, 0]".
  std::string name() const;
  /// The name of rotor-frame axis k (0 x, 1 y, 2 z): the global axis it is ("x", "y", "z") in an
  /// aligned frame, the primed rotor-frame one ("x'", "y'", "z'") in a skew frame.
  std::string axis_name(int k) const;
  /// The name of rotor-frame DOF kind `d`: its global name (ux … rz) in an aligned frame, its
  /// primed one (ux' … rz') in a skew frame.
  std::string dof_name(Dof d) const;
  /// The rotor-frame DOF kind a name gives: a global one (ux … rz) when the frame is aligned, a
  /// primed one (ux' … rz') when it is skew; nothing for anything else.
  std::optional<Dof> parse_dof(std::string_view name) const;

  bool operator==(const RotorFrame& o) const { return r_ == o.r_; }

 private:
  explicit RotorFrame(const Eigen::Matrix3d& r);

  Eigen::Matrix3d r_;
  std::optional<RotorAxis> aligned_;
};

/// The columns of `m`, 6 a node in the rotor frame's components (ux … rz), as the global ones: a
/// history of DOFs or of loads as a user reads it (real or complex). Each node's translations and
/// rotations turn by R.
template <class Derived>
typename Derived::PlainObject global_dof_columns(const RotorFrame& f,
                                                 const Eigen::MatrixBase<Derived>& m) {
  using Scalar = typename Derived::Scalar;
  const Eigen::Matrix<Scalar, 3, 3> rt = f.rotation().transpose().cast<Scalar>();
  if (m.cols() % 3 != 0) throw std::invalid_argument("global_dof_columns: not whole triplets");
  typename Derived::PlainObject out(m.rows(), m.cols());
  for (Index c = 0; c + 3 <= m.cols(); c += 3) out.middleCols(c, 3) = m.middleCols(c, 3) * rt;
  return out;
}

/// The rotor-frame DOF kinds as a 6 × 6 turn: global components = T · rotor-frame components.
Eigen::Matrix<double, 6, 6> node_rotation(const RotorFrame& f);

/// The turn of `nodes` nodes' DOFs, B = diag(T, …, T) with T of node_rotation: global
/// components = B · rotor-frame components, and a matrix on them M_global = B M Bᵀ.
SparseMatrix node_rotations(const RotorFrame& f, Index nodes);

/// A matrix on nodes' DOFs (6 a node) turned from the rotor frame into the global one, B M Bᵀ,
/// and back, Bᵀ M B; returned as it is when the two frames are one (a rotor along z).
SparseMatrix to_global_blocks(const RotorFrame& f, const SparseMatrix& m);
SparseMatrix to_rotor_frame_blocks(const RotorFrame& f, const SparseMatrix& m);

/// For an aligned frame, the global DOF kind that rotor-frame DOF kind `d` is (translations and
/// rotations alike), and the rotor-frame kind of global kind `d`. Nothing for a skew frame.
std::optional<Dof> global_dof_kind(const RotorFrame& f, Dof d);
std::optional<Dof> model_dof_kind(const RotorFrame& f, Dof d);

}  // namespace rubdyn
