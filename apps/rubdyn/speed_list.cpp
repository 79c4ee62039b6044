#include "speed_list.hpp"

#include <fmt/format.h>
#include <algorithm>
#include <charconv>
#include <cmath>
#include <stdexcept>

#include "rubdyn/core/units.hpp"

namespace rubdyn::cli {
namespace {

double parse_number(const std::string& s, const std::string& whole) {
  double v = 0;
  const char* end = s.data() + s.size();
  auto [ptr, ec] = std::from_chars(s.data(), end, v);
  if (ec != std::errc() || ptr != end || !std::isfinite(v))
    throw std::invalid_argument(fmt::format("'{}' in '{}' is not a number", s, whole));
  return v;
}

std::vector<std::string> split(const std::string& text, char sep) {
  std::vector<std::string> parts;
  std::size_t start = 0;
  while (true) {
    const std::size_t p = text.find(sep, start);
    parts.push_back(text.substr(start, p - start));
    if (p == std::string::npos) break;
    start = p + 1;
  }
  return parts;
}

}  // namespace

std::vector<double> parse_number_list(const std::string& text) {
  std::vector<double> out;
  for (const std::string& p : split(text, ',')) out.push_back(parse_number(p, text));
  return out;
}

std::vector<double> parse_speed_list(const std::string& text) {
  std::vector<double> out;
  if (text.find(':') != std::string::npos) {
    const auto parts = split(text, ':');
    if (parts.size() != 3)
      throw std::invalid_argument(fmt::format("'{}': expected start:stop:count", text));
    const double a = parse_number(parts[0], text), b = parse_number(parts[1], text);
    const double n = parse_number(parts[2], text);
    if (n < 2 || n != std::floor(n) || n > 100000)
      throw std::invalid_argument(fmt::format("'{}': count must be a whole number >= 2", text));
    if (!(b > a)) throw std::invalid_argument(fmt::format("'{}': stop must exceed start", text));
    const int count = static_cast<int>(n);
    for (int i = 0; i < count; ++i) out.push_back(a + (b - a) * i / (count - 1));
  } else {
    out = parse_number_list(text);
  }
  for (double v : out)
    if (v < 0) throw std::invalid_argument(fmt::format("'{}': the values must be >= 0", text));
  if (!std::is_sorted(out.begin(), out.end()) ||
      std::adjacent_find(out.begin(), out.end()) != out.end())
    throw std::invalid_argument(fmt::format("'{}': the values must be strictly ascending", text));
  return out;
}

std::vector<double> list_in_rad_s(const std::string& given, const char* name, double per_unit,
                                  const std::string& rad_s) {
  if (given.empty() == rad_s.empty())
    throw std::invalid_argument(
        fmt::format("give the {} with exactly one of {} and --rad-s",
                    std::string_view(name) == "--rpm" ? "speeds" : "frequencies", name));
  std::vector<double> v = parse_speed_list(given.empty() ? rad_s : given);
  if (!given.empty())
    for (double& s : v) s *= per_unit;
  return v;
}

std::vector<double> speeds_rad_s(const std::string& rpm, const std::string& rad_s) {
  return list_in_rad_s(rpm, "--rpm", rpm_to_rad_s(1.0), rad_s);
}

}  // namespace rubdyn::cli
