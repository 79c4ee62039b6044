#include "io/detail/plot_series.hpp"

#include <fmt/format.h>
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

}  // namespace rubdyn
