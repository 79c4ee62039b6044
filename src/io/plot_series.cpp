#include "io/detail/plot_series.hpp"

#include <fmt/format.h>
#include <algorithm>
#include <cmath>

#include "rubdyn/core/units.hpp"

namespace rubdyn {

const char* series_colour(std::size_t i) {
  static const char* const colours[] = {"#1f5fbf", "#c0392b", "#2e8b57",
                                        "#8e44ad", "#d35400", "#16a085"};
  return colours[i % (sizeof colours / sizeof *colours)];
}

std::string join_plots(const std::vector<std::string>& plots) {
  std::string s = "plot ";
  for (std::size_t i = 0; i < plots.size(); ++i) s += (i ? ", \\\n  " : "") + plots[i];
  return s + "\n";
}

double speed_in(SpeedUnit unit, double rad_s) {
  return unit == SpeedUnit::Rpm ? rad_s_to_rpm(rad_s) : rad_s;
}
const char* speed_unit_name(SpeedUnit unit) { return unit == SpeedUnit::Rpm ? "rpm" : "rad/s"; }
double frequency_in(SpeedUnit unit, double rad_s) {
  return unit == SpeedUnit::Rpm ? rad_s_to_hz(rad_s) : rad_s;
}
const char* frequency_unit_name(SpeedUnit unit) { return unit == SpeedUnit::Rpm ? "Hz" : "rad/s"; }
std::string speed_text(SpeedUnit unit, double rad_s) {
  return unit == SpeedUnit::Rpm ? fmt::format("{:.0f} rpm", rad_s_to_rpm(rad_s))
                                : fmt::format("{:.1f} rad/s", rad_s);
}

std::vector<double> unwrap_degrees(const std::vector<double>& wrapped) {
  std::vector<double> out = wrapped;
  for (std::size_t k = 1; k < out.size(); ++k) {
    double d = wrapped[k] - wrapped[k - 1];
    d -= 360.0 * std::ceil((d - 180.0) / 360.0);  // into (−180, 180]
    out[k] = out[k - 1] + d;
  }
  return out;
}

std::vector<std::size_t> envelope_rows(
    std::size_t count, std::size_t buckets,
    const std::vector<std::function<double(std::size_t)>>& curves) {
  std::vector<std::size_t> rows;
  if (count <= 3 * buckets || buckets == 0) {
    for (std::size_t k = 0; k < count; ++k) rows.push_back(k);
    return rows;
  }
  for (std::size_t b = 0; b < buckets; ++b) {
    const std::size_t first = b * count / buckets, end = (b + 1) * count / buckets;
    std::vector<std::size_t> kept{first};
    for (const auto& value : curves) {
      std::size_t low = first, high = first;
      double least = value(first), largest = least;  // each row's value computed once
      for (std::size_t k = first + 1; k < end; ++k) {
        const double v = value(k);
        if (v < least) {
          least = v;
          low = k;
        }
        if (v > largest) {
          largest = v;
          high = k;
        }
      }
      kept.push_back(low);
      kept.push_back(high);
    }
    std::sort(kept.begin(), kept.end());
    kept.erase(std::unique(kept.begin(), kept.end()), kept.end());
    rows.insert(rows.end(), kept.begin(), kept.end());
  }
  if (rows.back() != count - 1) rows.push_back(count - 1);
  return rows;
}

std::vector<std::size_t> strided_rows(std::size_t count, std::size_t most) {
  std::vector<std::size_t> rows;
  const std::size_t stride = std::max<std::size_t>(1, count / std::max<std::size_t>(most, 1));
  for (std::size_t k = 0; k < count; k += stride) rows.push_back(k);
  if (count > 0 && rows.back() != count - 1) rows.push_back(count - 1);
  return rows;
}

}  // namespace rubdyn
