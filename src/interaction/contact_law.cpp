#include "rubdyn/interaction/contact_law.hpp"

#include <fmt/format.h>
#include <cmath>

#include "rubdyn/core/error.hpp"

namespace rubdyn {

ContactLaw::Value ContactLaw::at(double penetration, double rate) const {
  Value v;
  double slope = 0;
  if (table) {
    v.elastic = (*table)(penetration);
    slope = table->slope(penetration);
  } else if (exponent == 1) {  // the linear law exactly, without a pow
    v.elastic = stiffness * penetration;
    slope = stiffness;
  } else {
    const double power = std::pow(penetration, exponent - 1);
    v.elastic = stiffness * power * penetration;
    slope = exponent * stiffness * power;
  }
  const double total = v.elastic + damping * rate;
  // Separating faster than the law can follow (c δ̇ < −N_e < 0): no force, and the elastic
  // energy it would have given back is lost to the motion at the rate −N_e δ̇.
  if (!(total > 0)) return {0, v.elastic, 0, 0, -v.elastic * rate};
  v.force = total;
  v.d_penetration = slope;
  v.d_rate = damping;
  v.dissipated_power = damping * rate * rate;
  return v;
}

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

}  // namespace rubdyn
