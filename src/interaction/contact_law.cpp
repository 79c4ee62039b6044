#include "rubdyn/interaction/contact_law.hpp"

#include <fmt/format.h>
#include <cmath>

#include "rubdyn/core/error.hpp"

namespace rubdyn {

void ContactLaw::check(std::string_view element) const {
  if (!table && !(stiffness > 0 && std::isfinite(stiffness)))
    throw ModelError(fmt::format("{}: give a stiffness > 0 or a force table", element));
  if (!(exponent >= 1 && std::isfinite(exponent)))
    throw ModelError(fmt::format("{}: the force exponent must be >= 1, got {}", element, exponent));
  if (table && exponent != 1)
    throw ModelError(
        fmt::format("{}: a force table and a force exponent exclude each other", element));
  if (!(damping >= 0 && std::isfinite(damping)))
    throw ModelError(fmt::format("{}: the contact damping must be >= 0, got {}", element, damping));
}

double ContactLaw::potential(double penetration) const {
  if (!(penetration > 0)) return 0;
  if (!table) return stiffness * std::pow(penetration, exponent + 1) / (exponent + 1);
  // The table's trapezoids up to δ (it is linear between its points and held beyond its last).
  const std::vector<double>& x = table->knots();
  double energy = 0, from = 0;
  for (std::size_t i = 1; i < x.size() && from < penetration; ++i) {
    const double to = std::min(x[i], penetration);
    energy += 0.5 * ((*table)(from) + (*table)(to)) * (to - from);
    from = to;
  }
  if (penetration > from) energy += (*table)(from) * (penetration - from);
  return energy;
}

}  // namespace rubdyn
