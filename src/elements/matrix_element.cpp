#include "rubdyn/elements/matrix_element.hpp"

#include <fmt/format.h>
#include <algorithm>
#include <cmath>

#include "rubdyn/core/error.hpp"

namespace rubdyn {
namespace {

SparseMatrix sparse(const Matrix& m) {
  SparseMatrix s = m.sparseView(0.0, 0.0);
  s.makeCompressed();
  return s;
}

}  // namespace

MatrixElement::MatrixElement(std::string name, std::vector<Index> nodes, SparseMatrix stiffness,
                             SparseMatrix mass, SparseMatrix damping)
    : Element(std::move(nodes)), name_(std::move(name)) {
  if (this->nodes().empty())
    throw ModelError(fmt::format("matrix element \"{}\": it has no nodes", name_));
  const Index n = local_size();
  const auto take = [&](SparseMatrix m, const char* what) {
    if (m.size() == 0) return SparseMatrix(n, n);
    if (m.rows() != n || m.cols() != n)
      throw ModelError(fmt::format("matrix element \"{}\": its {} matrix is {}x{}, expected {}x{}",
                                   name_, what, m.rows(), m.cols(), n, n));
    m.makeCompressed();
    for (Index k = 0; k < m.nonZeros(); ++k)
      if (!std::isfinite(m.valuePtr()[k]))
        throw ModelError(fmt::format("matrix element \"{}\": its {} matrix has an entry not finite",
                                     name_, what));
    return m;
  };
  stiffness_ = take(std::move(stiffness), "stiffness");
  mass_ = take(std::move(mass), "mass");
  damping_ = take(std::move(damping), "damping");
  zero_.resize(n, n);
  double scale = 0.0;
  for (Index k = 0; k < mass_.nonZeros(); ++k)
    scale = std::max(scale, std::abs(mass_.valuePtr()[k]));
  const SparseMatrix skew = mass_ - SparseMatrix(mass_.transpose());
  for (Index k = 0; k < skew.nonZeros(); ++k)
    if (std::abs(skew.valuePtr()[k]) > 1e-12 * scale)
      throw ModelError(
          fmt::format("matrix element \"{}\": its mass matrix is not symmetric", name_));
}

MatrixElement::MatrixElement(std::string name, std::vector<Index> nodes, const Matrix& stiffness,
                             const Matrix& mass, const Matrix& damping)
    : MatrixElement(std::move(name), std::move(nodes), sparse(stiffness), sparse(mass),
                    sparse(damping)) {}

const SparseMatrix* MatrixElement::sparse_matrix(MatrixKind kind) const {
  switch (kind) {
    case MatrixKind::Mass:
      return &mass_;
    case MatrixKind::Stiffness:
      return &stiffness_;
    case MatrixKind::Damping:
      return &damping_;
    default:
      return &zero_;
  }
}

}  // namespace rubdyn
