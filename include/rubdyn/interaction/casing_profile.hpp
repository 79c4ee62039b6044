// An out-of-round casing (theory.md §6.1): the clearance's change Δ(θ) (length) at the angle θ
// around the casing, from its measured values at angles, periodic and linear in θ between them.
// Empty: a round casing (Δ = 0).
#pragma once

#include <vector>

namespace rubdyn {

class CasingProfile {
 public:
  CasingProfile() = default;
  /// `angles` (rad) strictly ascending within one turn [θ₀, θ₀ + 2π), with the change at each
  /// (length). Throws ModelError for fewer than 2 points, unequal sizes, angles out of order or
  /// spanning a turn or more, or a value that is not finite.
  CasingProfile(std::vector<double> angles, std::vector<double> changes);
  bool round() const { return angles_.empty(); }
  /// Δ(θ) and dΔ/dθ (length/rad) at any θ (rad): the angle is taken modulo 2π.
  struct Value {
    double change = 0, slope = 0;
  };
  Value at(double theta) const;
  /// The smallest and largest change (the extremes: it is linear between the points).
  double min_change() const;
  double max_change() const;
  const std::vector<double>& angles() const { return angles_; }
  const std::vector<double>& changes() const { return changes_; }

 private:
  std::vector<double> angles_, changes_;
};

}  // namespace rubdyn
