// A stability map of the steady rub over a sweep's grid (`rubdyn stability SWEEP`): the first
// parameter of the sweep is the one the steady state is continued along (the x axis), the others
// pick the curves. For each case the steady synchronous rub and the eigenvalues of its
// linearisation (analysis/rub_stability.hpp); for each curve the onset — the first x at which the
// rub turns unstable — refined by bisection between the grid points around it.
#pragma once

#include <functional>
#include <optional>
#include <string>
#include <vector>

#include "rubdyn/analysis/rub_stability.hpp"
#include "rubdyn/study/sweep.hpp"

namespace rubdyn {

struct StabilityPoint {
  std::size_t case_id = 0;
  std::vector<double> values;  ///< the case's parameter values, in the sweep's order
  bool solved = false;         ///< false: no steady rub found (`message` says why)
  std::string message;
  double speed = 0;     ///< Ω (rad/s)
  RubStability result;  ///< valid when solved
};

struct StabilityCurve {
  std::vector<double> values;       ///< the values of the parameters after the first
  std::vector<std::size_t> points;  ///< indices into StabilityMap::points, ascending x
  /// Onset x and the grid bracket it was refined in; none if the curve never turns unstable
  /// (or is unstable from its first point: then `unstable_from_start`).
  std::optional<double> onset;
  double bracket_low = 0, bracket_high = 0;  ///< the grid points around the onset
  double refined_low = 0, refined_high = 0;  ///< the bisection's last bracket (stable, unstable)
  bool unstable_from_start = false;
  std::string note;  ///< e.g. why the bisection stopped early
};

struct StabilityMap {
  std::vector<StabilityPoint> points;  ///< in case order
  std::vector<StabilityCurve> curves;
  UnitSystem units = UnitSystem::SI;  ///< the cases' model's: the parameters' units
};

/// Computes the map. A curve's first steady state is found by continuation in the unbalance, or
/// failing that from its study's settled transient taken into the rotor frame; each next point is
/// continued from the last one solved. Monte Carlo sweeps are refused (InputError): a map needs
/// a grid or zip. `progress(done, total)` after each point.
/// `study_of` gives the study of each case and of each bisection point between two (every
/// case's study is made first, so a bad value stops the map before it starts); it is called
/// from several threads at once when `threads` > 1 (the curves run in parallel; the map does not
/// depend on the thread count). `progress` is called under a lock.
StabilityMap stability_map(const SweepDefinition& sweep, const CaseStudy& study_of,
                           const std::function<void(std::size_t, std::size_t)>& progress = {},
                           int threads = 1);

}  // namespace rubdyn
