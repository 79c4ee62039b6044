#include "rubdyn/elements/spring_damper.hpp"

namespace rubdyn {

SpringDamper::SpringDamper(Index node, SupportCoefficients coefficients, std::string name)
    : Element({node}), coefficients_(coefficients), name_(std::move(name)) {}

SpringDamper::SpringDamper(Index node_a, Index node_b, SupportCoefficients coefficients,
                           std::string name)
    : Element({node_a, node_b}), coefficients_(coefficients), name_(std::move(name)) {}

Matrix SpringDamper::expand(const Eigen::Matrix<double, 6, 6>& k) const {
  if (grounded()) return k;
  Matrix out(12, 12);
  out << k, -k, -k, k;
  return out;
}

Matrix SpringDamper::stiffness() const { return expand(coefficients_.stiffness); }
Matrix SpringDamper::damping() const { return expand(coefficients_.damping); }

}  // namespace rubdyn
