#include "rubdyn/study/sweep_design.hpp"

#include <fmt/format.h>
#include <charconv>
#include <cmath>
#include <numbers>
#include <random>

#include "rubdyn/core/error.hpp"

namespace rubdyn {

std::vector<double> spaced_values(double from, double to, int count, bool log) {
  if (count < 1) throw InputError({}, "", fmt::format("expected a count >= 1, got {}", count));
  if (!std::isfinite(from) || !std::isfinite(to))
    throw InputError({}, "", "the range ends must be finite");
  if (log && !(from > 0 && to > 0))
    throw InputError(
        {}, "",
        fmt::format("a log range needs from > 0 and to > 0, got from = {}, to = {}", from, to));
  std::vector<double> out(static_cast<std::size_t>(count));
  for (int i = 0; i < count; ++i) {
    const double f = count == 1 ? 0.0 : static_cast<double>(i) / (count - 1);
    double v = log ? std::exp(std::log(from) + f * (std::log(to) - std::log(from)))
                   : from + f * (to - from);
    if (!log && !std::isfinite(v)) v = (1 - f) * from + f * to;  // to − from overflowed
    // Rounded to 15 significant digits, so that 1e4 … 1e6 in three steps gives 1e5 and not
    // 100000.00000000001: no input is known to more digits. from_chars, unlike std::stod,
    // reads subnormal numbers (it keeps v if the text does not round-trip).
    double rounded = v;
    const std::string text = fmt::format("{:.15g}", v);
    std::from_chars(text.data(), text.data() + text.size(), rounded);
    out[static_cast<std::size_t>(i)] = v == 0.0 ? 0.0 : rounded;
  }
  out.front() = from;  // the ends exactly as written
  if (count > 1) out.back() = to;
  return out;
}

CaseTable grid_cases(const std::vector<std::vector<double>>& lists) {
  CaseTable out;
  if (lists.empty()) return out;
  std::size_t total = 1;
  for (const auto& l : lists) total *= l.size();
  out.reserve(total);
  for (std::size_t c = 0; c < total; ++c) {
    std::vector<double> row(lists.size());
    std::size_t rest = c;
    for (std::size_t p = lists.size(); p-- > 0;) {
      row[p] = lists[p][rest % lists[p].size()];
      rest /= lists[p].size();
    }
    out.push_back(std::move(row));
  }
  return out;
}

CaseTable zip_cases(const std::vector<std::vector<double>>& lists) {
  CaseTable out;
  if (lists.empty()) return out;
  for (std::size_t p = 1; p < lists.size(); ++p)
    if (lists[p].size() != lists[0].size())
      throw InputError(
          {}, "",
          fmt::format(
              "zipped lists must have the same length: list 1 has {} values, list {} has {}",
              lists[0].size(), p + 1, lists[p].size()));
  for (std::size_t c = 0; c < lists[0].size(); ++c) {
    std::vector<double> row;
    for (const auto& l : lists) row.push_back(l[c]);
    out.push_back(std::move(row));
  }
  return out;
}

CaseTable monte_carlo_cases(const std::vector<Distribution>& distributions, int samples,
                            std::uint64_t seed) {
  if (samples < 1) throw InputError({}, "", fmt::format("expected samples >= 1, got {}", samples));
  std::mt19937_64 rng(seed);
  // A uniform draw in (0, 1]: the top 53 bits of the generator's output, plus one.
  auto uniform = [&rng]() { return (static_cast<double>(rng() >> 11) + 1.0) * 0x1.0p-53; };
  auto normal = [&]() {
    const double u1 = uniform(), u2 = uniform();
    return std::sqrt(-2.0 * std::log(u1)) * std::cos(2.0 * std::numbers::pi * u2);
  };
  CaseTable out;
  out.reserve(static_cast<std::size_t>(samples));
  for (int s = 0; s < samples; ++s) {
    std::vector<double> row;
    for (const Distribution& d : distributions) {
      switch (d.kind) {
        case Distribution::Kind::Uniform:
          row.push_back(d.a + (d.b - d.a) * (1.0 - uniform()));  // in [a, b)
          break;
        case Distribution::Kind::Normal:
          row.push_back(d.a + d.b * normal());
          break;
        case Distribution::Kind::LogNormal:
          row.push_back(d.a * std::exp(d.b * normal()));
          break;
      }
    }
    out.push_back(std::move(row));
  }
  return out;
}

}  // namespace rubdyn
