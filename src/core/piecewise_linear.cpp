#include "rubdyn/core/piecewise_linear.hpp"

#include <algorithm>

#include "rubdyn/core/error.hpp"

namespace rubdyn {

PiecewiseLinear::PiecewiseLinear(double value) : x_{0.0}, y_{value} {}

PiecewiseLinear::PiecewiseLinear(std::vector<double> x, std::vector<double> y, Beyond beyond)
    : x_(std::move(x)), y_(std::move(y)), beyond_(beyond) {
  if (x_.empty() || x_.size() != y_.size())
    throw ModelError("a table needs matching, non-empty x and y lists");
  for (std::size_t i = 1; i < x_.size(); ++i)
    if (!(x_[i] > x_[i - 1])) throw ModelError("table x values must be strictly ascending");
}

double PiecewiseLinear::operator()(double x) const {
  if (x <= x_.front()) return y_.front();
  if (x >= x_.back()) {
    if (beyond_ == Beyond::ExtendLast && x_.size() > 1)
      return y_.back() +
             (x - x_.back()) * (y_.back() - y_[y_.size() - 2]) / (x_.back() - x_[x_.size() - 2]);
    return y_.back();
  }
  const auto i =
      static_cast<std::size_t>(std::upper_bound(x_.begin(), x_.end(), x) - x_.begin()) - 1;
  const double f = (x - x_[i]) / (x_[i + 1] - x_[i]);
  return y_[i] + f * (y_[i + 1] - y_[i]);
}

double PiecewiseLinear::slope(double x) const {
  if (x_.size() == 1 || x < x_.front()) return 0.0;
  if (x >= x_.back())
    return beyond_ == Beyond::ExtendLast
               ? (y_.back() - y_[y_.size() - 2]) / (x_.back() - x_[x_.size() - 2])
               : 0.0;
  const auto i =
      static_cast<std::size_t>(std::upper_bound(x_.begin(), x_.end(), x) - x_.begin()) - 1;
  return (y_[i + 1] - y_[i]) / (x_[i + 1] - x_[i]);
}

double PiecewiseLinear::min_value() const { return *std::min_element(y_.begin(), y_.end()); }

}  // namespace rubdyn
