#include "rubdyn/elements/spin_inertia.hpp"

#include <fmt/format.h>
#include <cmath>

#include "rubdyn/core/error.hpp"

namespace rubdyn {

SpinInertia::SpinInertia(Index node, double polar_inertia)
    : Element({node}), polar_inertia_(polar_inertia) {
  if (!(polar_inertia_ >= 0) || !std::isfinite(polar_inertia_))
    throw ModelError(
        fmt::format("spin inertia: the polar inertia must be >= 0, got {}", polar_inertia_));
}

Matrix SpinInertia::gyroscopic() const {
  Matrix g = zero();
  g(3, 4) = polar_inertia_;
  g(4, 3) = -polar_inertia_;
  return g;
}

}  // namespace rubdyn
