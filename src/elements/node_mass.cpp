#include "rubdyn/elements/node_mass.hpp"

#include <fmt/format.h>
#include <Eigen/Eigenvalues>

#include "rubdyn/core/error.hpp"

namespace rubdyn {
namespace {

Eigen::Matrix3d cross_matrix(const Eigen::Vector3d& c) {
  Eigen::Matrix3d s;
  s << 0, -c.z(), c.y(), c.z(), 0, -c.x(), -c.y(), c.x(), 0;
  return s;
}

}  // namespace

Matrix6 rigid_body_mass(double m, const Eigen::Matrix3d& inertia, const Eigen::Vector3d& offset) {
  const Eigen::Matrix3d s = cross_matrix(offset);
  Matrix6 out;
  out.topLeftCorner<3, 3>() = m * Eigen::Matrix3d::Identity();
  out.topRightCorner<3, 3>() = -m * s;
  out.bottomLeftCorner<3, 3>() = m * s;
  out.bottomRightCorner<3, 3>() = inertia - m * s * s;  // −S² = cᵀc I − c cᵀ
  return out;
}

NodeMass::NodeMass(Index node, const Matrix6& mass) : Element({node}), mass_(mass) {
  if (!mass_.allFinite()) throw ModelError("mass element: its matrix has an entry not finite");
  const double scale = mass_.cwiseAbs().maxCoeff();
  // Round-off of a matrix built from an offset is about 1e-15 of its largest entry.
  if ((mass_ - mass_.transpose()).cwiseAbs().maxCoeff() > 1e-12 * scale)
    throw ModelError("mass element: its mass matrix is not symmetric");
  const Eigen::SelfAdjointEigenSolver<Matrix6> eig(mass_);
  if (eig.eigenvalues().minCoeff() < -1e-12 * scale)
    throw ModelError(fmt::format(
        "mass element: its mass matrix has a negative eigenvalue ({:g}): no rigid body has that "
        "(check the signs of the products of inertia)",
        eig.eigenvalues().minCoeff()));
}

}  // namespace rubdyn
