#include "rubdyn/model/loads.hpp"

#include <cmath>

namespace rubdyn {

Eigen::Vector2d unbalance_force(const Unbalance& u, double t, double psi, double speed,
                                double acceleration) {
  if (t < u.onset) return Eigen::Vector2d::Zero();
  const double theta = psi + u.phase;
  const double c = std::cos(theta), s = std::sin(theta);
  return {u.amount * (speed * speed * c + acceleration * s),
          u.amount * (speed * speed * s - acceleration * c)};
}

}  // namespace rubdyn
