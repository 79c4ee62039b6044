// The cases of a parameter sweep: value lists (given, or evenly spaced on a linear or a log
// scale) combined as a full grid or zipped, or Monte Carlo draws from seeded distributions.
// Deterministic: the same inputs give the same cases on any machine, thread or rank count.
#pragma once

#include <cstdint>
#include <vector>

namespace rubdyn {

/// One row per case, one value per parameter (in the parameters' order).
using CaseTable = std::vector<std::vector<double>>;

/// `count` values from `from` to `to` (both included; `from` alone if count = 1), evenly spaced,
/// or evenly spaced in log(value) if `log` (then from, to > 0); rounded to 15 significant
/// digits (1e4 … 1e6 in 3 gives exactly 1e5). Throws InputError.
std::vector<double> spaced_values(double from, double to, int count, bool log);

/// Every combination of the lists (full factorial): the first list varies slowest, the last
/// fastest, as nested loops in list order.
CaseTable grid_cases(const std::vector<std::vector<double>>& lists);

/// Case i takes the i-th value of every list; the lists must have the same length (else
/// InputError).
CaseTable zip_cases(const std::vector<std::vector<double>>& lists);

struct Distribution {
  enum class Kind { Uniform, Normal, LogNormal };
  Kind kind = Kind::Uniform;
  /// Uniform: a = min, b = max. Normal: a = mean, b = standard deviation.
  /// LogNormal: a = median (> 0), b = σ of log(value).
  double a = 0, b = 1;
};

/// `samples` cases drawn from a std::mt19937_64 seeded with `seed`, sample by sample and, within a
/// sample, parameter by parameter. The transforms are written out (53-bit uniforms, Box–Muller
/// with two uniforms per normal draw), not left to the standard library's distributions, so the
/// values do not depend on the library either.
CaseTable monte_carlo_cases(const std::vector<Distribution>& distributions, int samples,
                            std::uint64_t seed);

}  // namespace rubdyn
