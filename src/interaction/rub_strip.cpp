#include "rubdyn/interaction/rub_strip.hpp"

#include <fmt/format.h>
#include <algorithm>
#include <cmath>
#include <numbers>

#include "rubdyn/core/error.hpp"

namespace rubdyn {

RubStrip::RubStrip(RubStripParameters p, std::string_view element) : p_(p) {
  if (!wears()) return;
  if (p_.sectors < 3 || p_.sectors > 100000)
    throw ModelError(fmt::format("{}: the rub strip needs 3 to 100000 wear sectors, got {}",
                                 element, p_.sectors));
  if (!(p_.depth > 0))
    throw ModelError(fmt::format("{}: the rub strip's depth must be > 0", element));
  if (p_.law == RubStripParameters::Law::Archard &&
      (!(p_.coefficient > 0 && std::isfinite(p_.coefficient)) ||
       !(p_.radius > 0 && std::isfinite(p_.radius))))
    throw ModelError(fmt::format(
        "{}: Archard wear needs a wear coefficient > 0 and the strip's radius > 0", element));
}

std::vector<double> RubStrip::angles() const {
  std::vector<double> a;
  for (int k = 0; k < p_.sectors; ++k)
    a.push_back(p_.first_angle + 2 * std::numbers::pi * k / p_.sectors);
  return a;
}

RubStrip::Share RubStrip::at(double theta) const {
  // A diverged trial state gives no angle: angle 0, never an index from a NaN (its step is
  // rejected for its non-finite force).
  if (!std::isfinite(theta)) return {0, 1 % p_.sectors, 0.0};
  const double x = (theta - p_.first_angle) / (2 * std::numbers::pi) * p_.sectors;
  const double f = std::floor(x);
  Share s;
  s.t = x - f;
  s.a = static_cast<Index>(f) % p_.sectors;
  if (s.a < 0) s.a += p_.sectors;
  s.b = (s.a + 1) % p_.sectors;
  return s;
}

double RubStrip::depth(const Vector& state, double theta) const {
  if (!wears()) return 0;
  const Share s = at(theta);
  return (1 - s.t) * state[s.a] + s.t * state[s.b];
}

double RubStrip::force_depth_slope(const Vector& state, double theta) const {
  if (p_.law != RubStripParameters::Law::Archard) return 0;
  const Share s = at(theta);
  return (state[s.b] - state[s.a]) * p_.sectors / (2 * std::numbers::pi);
}

void RubStrip::wear(double theta, double raw, double normal_force, double slip_speed, double h,
                    Vector& next) const {
  if (!wears() || !(raw > 0)) return;
  const Share s = at(theta);
  if (p_.law == RubStripParameters::Law::Immediate) {
    const double reach = std::min(raw, p_.depth);
    next[s.a] = std::max(next[s.a], reach);
    next[s.b] = std::max(next[s.b], reach);
    return;
  }
  // Archard: area h k N |v| as depth over each angle's arc 2πR/S, by the weights.
  const double arc = 2 * std::numbers::pi * p_.radius / p_.sectors;
  const double removed = h * p_.coefficient * normal_force * std::abs(slip_speed) / arc;
  next[s.a] = std::min(p_.depth, next[s.a] + (1 - s.t) * removed);
  next[s.b] = std::min(p_.depth, next[s.b] + s.t * removed);
}

void RubStrip::wear_at(Index k, double raw, double normal_force, double slip_speed, double h,
                       Vector& next) const {
  if (!wears() || !(raw > 0)) return;
  if (p_.law == RubStripParameters::Law::Immediate) {
    next[k] = std::max(next[k], std::min(raw, p_.depth));
    return;
  }
  const double arc = 2 * std::numbers::pi * p_.radius / p_.sectors;
  next[k] =
      std::min(p_.depth, next[k] + h * p_.coefficient * normal_force * std::abs(slip_speed) / arc);
}

double RubStrip::step_share(double h, double contact_stiffness, double slip_speed) const {
  if (p_.law != RubStripParameters::Law::Archard) return 0;
  return h * p_.coefficient * contact_stiffness * std::abs(slip_speed) * p_.sectors /
         (2 * std::numbers::pi * p_.radius);
}

std::vector<std::string> RubStrip::step_warnings(std::string_view element, double h,
                                                 const ContactLaw& law, double slip_speed) const {
  if (law.table || law.exponent != 1) return {};
  const double share = step_share(h, law.stiffness, slip_speed);
  if (!(share > 0.01)) return {};
  return {fmt::format(
      "{}: a step wears {:.3g} of a penetration (h k K v S/(2 pi R) at the start's speed): the "
      "wear is explicit in the step and its work is then off by several per cent of itself or "
      "more; shorten the time step or use fewer sectors",
      element, share)};
}

}  // namespace rubdyn
