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

}  // namespace rubdyn
