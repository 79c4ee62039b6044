// Basic numeric types and the degree-of-freedom layout shared by every layer.
#pragma once

#include <Eigen/Core>
#include <Eigen/SparseCore>
#include <complex>
#include <string_view>

namespace rubdyn {

using Index = Eigen::Index;
using Complex = std::complex<double>;
using Vector = Eigen::VectorXd;
using Matrix = Eigen::MatrixXd;
using ComplexVector = Eigen::VectorXcd;
using ComplexMatrix = Eigen::MatrixXcd;
using SparseMatrix = Eigen::SparseMatrix<double>;

/// Degrees of freedom per node, in the order of docs/theory.md §1: ux, uy, uz, rx, ry, rz.
inline constexpr int kDofsPerNode = 6;

enum class Dof : int { Ux = 0, Uy = 1, Uz = 2, Rx = 3, Ry = 4, Rz = 5 };

/// Global index of DOF `dof` of the node at position `node_index` in the model.
constexpr Index global_dof(Index node_index, Dof dof) {
  return node_index * kDofsPerNode + static_cast<Index>(dof);
}

constexpr std::string_view dof_name(Dof dof) {
  switch (dof) {
    case Dof::Ux:
      return "ux";
    case Dof::Uy:
      return "uy";
    case Dof::Uz:
      return "uz";
    case Dof::Rx:
      return "rx";
    case Dof::Ry:
      return "ry";
    case Dof::Rz:
      return "rz";
  }
  return "?";
}

/// Lateral DOFs carry bending (ux, uy, rx, ry); uz is axial, rz torsional.
constexpr bool is_lateral(Dof dof) {
  return dof == Dof::Ux || dof == Dof::Uy || dof == Dof::Rx || dof == Dof::Ry;
}

}  // namespace rubdyn
