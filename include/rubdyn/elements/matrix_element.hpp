// Matrices given on a set of nodes' DOFs (NASTRAN's DMIG, K2GG/M2GG/B2GG): a reduced
// superelement of the airframe or pylon that users will not remodel, added as it is.
#pragma once

#include <string>

#include "rubdyn/elements/element.hpp"

namespace rubdyn {

class MatrixElement final : public Element {
 public:
  /// `stiffness`, `mass`, `damping`: square, of size 6 · nodes.size(), on the nodes' DOFs in
  /// order (ux, uy, uz, rx, ry, rz of each); an empty matrix is zero. Held sparse (a DMIG on
  /// thousands of DOFs is mostly zero). Throws ModelError for a wrong size, a non-finite entry,
  /// or a mass matrix that is not symmetric.
  MatrixElement(std::string name, std::vector<Index> nodes, SparseMatrix stiffness,
                SparseMatrix mass, SparseMatrix damping);
  /// The same from dense matrices.
  MatrixElement(std::string name, std::vector<Index> nodes, const Matrix& stiffness,
                const Matrix& mass, const Matrix& damping);

  std::string_view kind() const override { return "matrix"; }
  std::string_view name() const override { return name_; }
  Matrix stiffness() const override { return Matrix(stiffness_); }
  Matrix mass() const override { return Matrix(mass_); }
  Matrix damping() const override { return Matrix(damping_); }
  const SparseMatrix* sparse_matrix(MatrixKind kind) const override;

 private:
  std::string name_;
  SparseMatrix stiffness_, mass_, damping_, zero_;
};

}  // namespace rubdyn
