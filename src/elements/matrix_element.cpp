#include "rubdyn/elements/matrix_element.hpp"

#include <fmt/format.h>

#include "rubdyn/core/error.hpp"

namespace rubdyn {

MatrixElement::MatrixElement(std::string name, std::vector<Index> nodes, Matrix stiffness,
                             Matrix mass, Matrix damping)
    : Element(std::move(nodes)), name_(std::move(name)) {
  if (this->nodes().empty())
    throw ModelError(fmt::format("matrix element \"{}\": it has no nodes", name_));
  const Index n = local_size();
  const auto take = [&](Matrix m, const char* what) {
    if (m.size() == 0) return Matrix(Matrix::Zero(n, n));
    if (m.rows() != n || m.cols() != n)
      throw ModelError(fmt::format("matrix element \"{}\": its {} matrix is {}x{}, expected {}x{}",
                                   name_, what, m.rows(), m.cols(), n, n));
    if (!m.allFinite())
      throw ModelError(
          fmt::format("matrix element \"{}\": its {} matrix has an entry not finite", name_, what));
    return m;
  };
  stiffness_ = take(std::move(stiffness), "stiffness");
  mass_ = take(std::move(mass), "mass");
  damping_ = take(std::move(damping), "damping");
  const double scale = mass_.cwiseAbs().maxCoeff();
  if ((mass_ - mass_.transpose()).cwiseAbs().maxCoeff() > 1e-12 * scale)
    throw ModelError(fmt::format("matrix element \"{}\": its mass matrix is not symmetric", name_));
}

}  // namespace rubdyn
