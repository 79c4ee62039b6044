// A piecewise-linear function y(x) through points with strictly ascending x, held constant
// beyond the ends (tables of force vs penetration, friction vs time).
#pragma once

#include <vector>

namespace rubdyn {

class PiecewiseLinear {
 public:
  /// A constant.
  explicit PiecewiseLinear(double value = 0.0);
  /// Throws std::invalid_argument unless x is strictly ascending and sizes match (≥ 1 point).
  PiecewiseLinear(std::vector<double> x, std::vector<double> y);

  double operator()(double x) const;
  /// dy/dx (0 beyond the ends; right-sided at the points).
  double slope(double x) const;
  bool is_constant() const { return x_.size() == 1; }

 private:
  std::vector<double> x_, y_;
};

}  // namespace rubdyn
