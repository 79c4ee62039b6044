#include "rubdyn/interaction/casing_profile.hpp"

#include <fmt/format.h>
#include <algorithm>
#include <cmath>
#include <numbers>

#include "rubdyn/core/error.hpp"

namespace rubdyn {

constexpr double kTurn = 2 * std::numbers::pi;

CasingProfile::CasingProfile(std::vector<double> angles, std::vector<double> changes)
    : angles_(std::move(angles)), changes_(std::move(changes)) {
  if (angles_.size() < 2 || angles_.size() != changes_.size())
    throw ModelError(
        fmt::format("a casing profile needs at least 2 angles with one change each (got {} and {})",
                    angles_.size(), changes_.size()));
  for (std::size_t i = 0; i < angles_.size(); ++i) {
    if (!std::isfinite(angles_[i]) || !std::isfinite(changes_[i]))
      throw ModelError("a casing profile's angles and changes must be finite");
    if (i > 0 && !(angles_[i] > angles_[i - 1]))
      throw ModelError("a casing profile's angles must be strictly ascending");
  }
  if (!(angles_.back() - angles_.front() < kTurn))
    throw ModelError("a casing profile's angles must lie within one turn (less than 360°)");
}

CasingProfile::Value CasingProfile::at(double theta) const {
  if (round()) return {};
  // θ in [θ₀, θ₀ + 2π); the segment after the last point closes the turn back to the first.
  const double t =
      angles_.front() + std::fmod(std::fmod(theta - angles_.front(), kTurn) + kTurn, kTurn);
  const auto upper = std::upper_bound(angles_.begin(), angles_.end(), t);
  const std::size_t i = static_cast<std::size_t>(upper - angles_.begin()) - 1;
  const bool closing = i + 1 == angles_.size();
  const double a0 = angles_[i], a1 = closing ? angles_.front() + kTurn : angles_[i + 1];
  const double c0 = changes_[i], c1 = closing ? changes_.front() : changes_[i + 1];
  const double slope = (c1 - c0) / (a1 - a0);
  return {c0 + slope * (t - a0), slope};
}

double CasingProfile::min_change() const {
  return round() ? 0.0 : *std::min_element(changes_.begin(), changes_.end());
}

double CasingProfile::max_change() const {
  return round() ? 0.0 : *std::max_element(changes_.begin(), changes_.end());
}

}  // namespace rubdyn
