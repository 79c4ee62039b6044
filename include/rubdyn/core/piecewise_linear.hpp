// A piecewise-linear function y(x) through points with strictly ascending x (tables of force vs
// penetration, friction vs time). Beyond the ends it is held constant, or, for a force table,
// extended with the slope of its last segment (a casing does not go soft past the table).
#pragma once

#include <vector>

namespace rubdyn {

class PiecewiseLinear {
 public:
  /// A constant.
  explicit PiecewiseLinear(double value = 0.0);
  /// Throws ModelError unless x is strictly ascending and sizes match (≥ 1 point).
  enum class Beyond { Hold, ExtendLast };
  PiecewiseLinear(std::vector<double> x, std::vector<double> y, Beyond beyond = Beyond::Hold);

  double operator()(double x) const;
  /// dy/dx (right-sided at the points; beyond the ends 0, or the last slope if extended).
  double slope(double x) const;
  bool is_constant() const { return x_.size() == 1; }
  /// The x of the points (where the slope jumps).
  const std::vector<double>& knots() const { return x_; }
  /// The y of the points.
  const std::vector<double>& values() const { return y_; }
  /// The smallest value at the points (a lower bound of the function: it is linear between them).
  double min_value() const;

 private:
  std::vector<double> x_, y_;
  Beyond beyond_ = Beyond::Hold;
};

}  // namespace rubdyn
