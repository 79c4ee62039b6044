#include "rubdyn/model/loads.hpp"

#include <cmath>

namespace rubdyn {

void add_unbalance_forces(const std::vector<Unbalance>& unbalances, double t, double psi,
                          double speed, double acceleration, Vector& force) {
  for (const Unbalance& u : unbalances) {
    if (t < u.onset) continue;
    const double theta = psi + u.phase;
    const double c = std::cos(theta), s = std::sin(theta);
    force[global_dof(u.node, Dof::Ux)] += u.amount * (speed * speed * c + acceleration * s);
    force[global_dof(u.node, Dof::Uy)] += u.amount * (speed * speed * s - acceleration * c);
  }
}

}  // namespace rubdyn
