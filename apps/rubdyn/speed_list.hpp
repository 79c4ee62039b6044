// Parses speed lists given on the command line: "3000", "0,1000,2500" or "start:stop:count".
#pragma once

#include <string>
#include <vector>

namespace rubdyn::cli {

/// Values in the unit the option names; throws std::invalid_argument with a readable message.
std::vector<double> parse_speed_list(const std::string& text);
std::vector<double> parse_number_list(const std::string& text);

/// The speed list given with exactly one of --rpm and --rad-s, in rad/s.
std::vector<double> speeds_rad_s(const std::string& rpm, const std::string& rad_s);

/// A list given with exactly one of two options, in rad/s: `given` of option `name` in a unit of
/// `per_unit` rad/s each (rpm: π/30; Hz: 2π), or `rad_s`.
std::vector<double> list_in_rad_s(const std::string& given, const char* name, double per_unit,
                                  const std::string& rad_s);

}  // namespace rubdyn::cli
