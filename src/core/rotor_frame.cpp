#include "rubdyn/core/rotor_frame.hpp"

#include <fmt/format.h>

#include <Eigen/Geometry>

#include <cmath>
#include <vector>

namespace rubdyn {
namespace {

// The global axis (0 x, 1 y, 2 z) that the aligned frame along `a` takes as its k-th.
int cyclic_axis(RotorAxis a, int k) {
  const int shift = a == RotorAxis::X ? 1 : a == RotorAxis::Y ? 2 : 0;
  return (k + shift) % 3;
}

Eigen::Matrix3d aligned_rotation(RotorAxis a) {
  Eigen::Matrix3d r = Eigen::Matrix3d::Zero();
  for (int k = 0; k < 3; ++k) r(cyclic_axis(a, k), k) = 1.0;
  return r;
}

}  // namespace

RotorFrame::RotorFrame(RotorAxis a) : r_(aligned_rotation(a)), aligned_(a) {}

RotorFrame::RotorFrame(const Eigen::Matrix3d& r) : r_(r) {}

std::optional<RotorFrame> RotorFrame::along(const Eigen::Vector3d& direction) {
  const double length = direction.norm();
  if (!std::isfinite(length) || length == 0.0) return std::nullopt;
  const Eigen::Vector3d z = direction / length;
  for (RotorAxis a : {RotorAxis::X, RotorAxis::Y, RotorAxis::Z})
    if (z[cyclic_axis(a, 2)] > 0 &&
        std::hypot(z[cyclic_axis(a, 0)], z[cyclic_axis(a, 1)]) <= kAlignedTolerance)
      return RotorFrame(a);
  // x' from the aligned frame of the axis's largest component: continuous as the axis leaves it.
  Eigen::Index dominant = 0;
  z.cwiseAbs().maxCoeff(&dominant);
  const RotorAxis nearest = dominant == 0   ? RotorAxis::X
                            : dominant == 1 ? RotorAxis::Y
                                            : RotorAxis::Z;
  const Eigen::Vector3d e = Eigen::Vector3d::Unit(cyclic_axis(nearest, 0));
  const Eigen::Vector3d x = (e - e.dot(z) * z).normalized();
  Eigen::Matrix3d r;
  r.col(0) = x;
  r.col(1) = z.cross(x);
  r.col(2) = z;
  return RotorFrame(r);
}

std::string RotorFrame::name() const {
  if (aligned_) return std::string(to_string(*aligned_));
  return fmt::format("[{:.6g}, {:.6g}, {:.6g}]", r_(0, 2), r_(1, 2), r_(2, 2));
}

std::string RotorFrame::axis_name(int k) const {
  if (aligned_) return std::string(1, "xyz"[cyclic_axis(*aligned_, k)]);
  return std::string(1, "xyz"[k]) + "'";
}

std::string RotorFrame::dof_name(Dof d) const {
  if (const auto g = global_dof_kind(*this, d)) return std::string(rubdyn::dof_name(*g));
  return std::string(rubdyn::dof_name(d)) + "'";
}

std::optional<Dof> RotorFrame::parse_dof(std::string_view name) const {
  for (int d = 0; d < kDofsPerNode; ++d) {
    const Dof kind = static_cast<Dof>(d);
    if (!aligned_ && name == std::string(rubdyn::dof_name(kind)) + "'") return kind;
    if (aligned_ && name == rubdyn::dof_name(kind)) return model_dof_kind(*this, kind);
  }
  return std::nullopt;
}

Eigen::Matrix<double, 6, 6> node_rotation(const RotorFrame& f) {
  Eigen::Matrix<double, 6, 6> t = Eigen::Matrix<double, 6, 6>::Zero();
  t.topLeftCorner<3, 3>() = f.rotation();
  t.bottomRightCorner<3, 3>() = f.rotation();
  return t;
}

SparseMatrix node_rotations(const RotorFrame& f, Index nodes) {
  const Eigen::Matrix<double, 6, 6> t = node_rotation(f);
  std::vector<Eigen::Triplet<double>> entries;
  entries.reserve(static_cast<std::size_t>(nodes) * 18);
  for (Index n = 0; n < nodes; ++n)
    for (Index r = 0; r < kDofsPerNode; ++r)
      for (Index c = 0; c < kDofsPerNode; ++c)
        if (t(r, c) != 0.0)
          entries.emplace_back(n * kDofsPerNode + r, n * kDofsPerNode + c, t(r, c));
  SparseMatrix b(nodes * kDofsPerNode, nodes * kDofsPerNode);
  b.setFromTriplets(entries.begin(), entries.end());
  return b;
}

SparseMatrix to_global_blocks(const RotorFrame& f, const SparseMatrix& m) {
  if (f.aligned() == RotorAxis::Z) return m;
  const SparseMatrix b = node_rotations(f, m.rows() / kDofsPerNode);
  return SparseMatrix(b * m * SparseMatrix(b.transpose()));
}

SparseMatrix to_rotor_frame_blocks(const RotorFrame& f, const SparseMatrix& m) {
  if (f.aligned() == RotorAxis::Z) return m;
  const SparseMatrix b = node_rotations(f, m.rows() / kDofsPerNode);
  return SparseMatrix(SparseMatrix(b.transpose()) * m * b);
}

std::optional<Dof> global_dof_kind(const RotorFrame& f, Dof d) {
  if (!f.aligned()) return std::nullopt;
  const int i = static_cast<int>(d);
  return static_cast<Dof>(i / 3 * 3 + cyclic_axis(*f.aligned(), i % 3));
}

std::optional<Dof> model_dof_kind(const RotorFrame& f, Dof d) {
  if (!f.aligned()) return std::nullopt;
  const int i = static_cast<int>(d);
  for (int k = 0; k < 3; ++k)
    if (cyclic_axis(*f.aligned(), k) == i % 3) return static_cast<Dof>(i / 3 * 3 + k);
  return std::nullopt;
}

}  // namespace rubdyn
