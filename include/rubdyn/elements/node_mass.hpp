// A rigid mass at a node: a full 6×6 mass matrix on (ux, uy, uz, rx, ry, rz), as NASTRAN's
// CONM1, or built from a mass, its inertia about its centre of gravity and the offset of that
// centre from the node, as CONM2.
#pragma once

#include "rubdyn/elements/element.hpp"

namespace rubdyn {

using Matrix6 = Eigen::Matrix<double, 6, 6>;

/// The 6×6 mass matrix at a node of a rigid body of mass `m` whose centre of gravity sits at
/// `offset` from the node (length unit, global frame), with inertia tensor `inertia` about that
/// centre (mass·length², global axes): u_cg = u + θ × offset, so
/// M = [m I, −m S(c); m S(c), J + m (cᵀc I − c cᵀ)] with S(c) θ = c × θ.
Matrix6 rigid_body_mass(double m, const Eigen::Matrix3d& inertia, const Eigen::Vector3d& offset);

class NodeMass final : public Element {
 public:
  /// Throws ModelError unless `mass` is finite, symmetric and positive semi-definite.
  NodeMass(Index node, const Matrix6& mass);
  std::string_view kind() const override { return "mass"; }
  Matrix mass() const override { return mass_; }
  const Matrix6& matrix() const { return mass_; }

 private:
  Matrix6 mass_;
};

}  // namespace rubdyn
