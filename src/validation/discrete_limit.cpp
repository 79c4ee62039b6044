#include "rubdyn/validation/discrete_limit.hpp"

#include <fmt/format.h>

#include <algorithm>
#include <cmath>
#include <numbers>

#include "rubdyn/interaction/bladed_disk.hpp"
#include "rubdyn/interaction/gap_ring.hpp"
#include "rubdyn/interaction/radial_gap.hpp"
#include "rubdyn/validation/study_runs.hpp"

namespace rubdyn::validation {
namespace {

constexpr double kStiffness = 5e5, kClearance = 0.2;  // lbf/in, in
constexpr int kDiskNode = 1;                          // the disk of the reference rotor

class Runs {
 public:
  Runs(const ValidationInputs& inputs, DiscreteLimitMeasurement& m)
      : inputs_(inputs),
        study_(read_example_study(inputs, "paper/fig6_radial_gap_6000rpm.toml")),
        m_(m) {
    study_.transient.duration = 0.3;
  }

  std::vector<double> radius(InteractionSpec casing, const std::string& stem = "",
                             const std::string& title = "") {
    Study s = study_;
    s.interactions = {std::move(casing)};
    const TransientResult r = simulate(s);
    if (r.status != TransientResult::Status::Completed) ++m_.incomplete_runs;
    if (!stem.empty()) {
      s.title = title;
      for (std::string& p : run_pictures(inputs_, s, r, stem)) m_.pictures.push_back(std::move(p));
    }
    return radial_history(r);
  }

  std::vector<double> linear_gap() {
    RadialGapParameters p;
    p.clearance = kClearance;
    p.stiffness = kStiffness;
    return radius(InteractionSpec{"gap", kDiskNode, std::nullopt, p});
  }

  // The radial gap with the N → ∞ law of the discrete models as its force table.
  std::vector<double> limit_law_gap() {
    std::vector<double> pen, force;
    for (int i = 0; i <= 400; ++i) {
      const double delta = 3.0 * i / 400, rho = kClearance + delta;
      const double a = std::acos(kClearance / rho);
      pen.push_back(delta);
      force.push_back(2 * kStiffness / std::numbers::pi * (rho * a - kClearance * std::sin(a)));
    }
    RadialGapParameters p;
    p.clearance = kClearance;
    p.force_table = PiecewiseLinear(pen, force, PiecewiseLinear::Beyond::ExtendLast);
    return radius(InteractionSpec{"gap", kDiskNode, std::nullopt, p});
  }

  std::vector<double> ring(int n) {
    GapRingParameters p;
    p.count = n;
    p.opening = kClearance;
    p.closed_stiffness = GapRingParameters::closed_stiffness_for_radial(kStiffness, n);
    return radius(InteractionSpec{"ring", kDiskNode, std::nullopt, p});
  }

  std::vector<double> blades(int n) {
    BladedDiskParameters p;
    p.blades = n;
    p.tip_radius = 10.0;
    p.casing_radius = 10.0 + kClearance;
    p.stiffness = 4 * kStiffness / n;
    const bool drawn = n == 4 || n == 16;  // the paper's Fig. 10 pair
    return radius(InteractionSpec{"fan", kDiskNode, std::nullopt, p},
                  drawn ? fmt::format("fig10_blades_{}_0.3s", n) : "",
                  fmt::format("Fig. 10: {} rigid blades, 6000 rpm, 0.3 s", n));
  }

 private:
  ValidationInputs inputs_;
  Study study_;
  DiscreteLimitMeasurement& m_;
};

double deviation(const std::vector<double>& a, const std::vector<double>& reference) {
  double d = 0, s = 0;
  for (std::size_t k = 0; k < a.size(); ++k) {
    d += (a[k] - reference[k]) * (a[k] - reference[k]);
    s += reference[k] * reference[k];
  }
  return std::sqrt(d / s);
}

}  // namespace

DiscreteLimitMeasurement measure_discrete_limit(const ValidationInputs& inputs) {
  DiscreteLimitMeasurement m;
  Runs runs(inputs, m);
  const std::vector<double> gap = runs.linear_gap(), limit = runs.limit_law_gap();
  for (std::size_t k = 0; k < m.ring_sizes.size(); ++k) {
    const std::vector<double> r = runs.ring(m.ring_sizes[k]);
    m.ring_to_limit[k] = deviation(r, limit);
    m.ring_to_gap[k] = deviation(r, gap);
  }
  m.limit_to_gap = deviation(limit, gap);
  const std::vector<double> many = runs.blades(256);
  m.blades4 = deviation(runs.blades(4), many);
  m.blades16 = deviation(runs.blades(16), many);
  m.blades64 = deviation(runs.blades(64), many);
  m.blades256_to_limit = deviation(many, limit);
  m.blades256_to_gap = deviation(many, gap);
  return m;
}

std::vector<ClaimResult> discrete_limit_claims(const DiscreteLimitMeasurement& m) {
  const bool blades = m.incomplete_runs == 0 && m.blades16 < 0.05 && m.blades4 > 0.15 &&
                      m.blades64 < 0.25 * m.blades16 && m.blades256_to_gap > 0.3;
  // From 16 elements on, each doubling divides the deviation from the limit law by about 4.
  bool rings = m.incomplete_runs == 0 && m.ring_to_limit[4] < 1e-3 &&
               m.ring_to_limit[2] / m.ring_to_limit[3] > 2.5 &&
               m.ring_to_limit[3] / m.ring_to_limit[4] > 2.5;
  for (double d : m.ring_to_gap) rings = rings && d > 0.3;
  std::vector<ClaimNumber> ring_numbers;
  for (std::size_t k = 0; k < m.ring_sizes.size(); ++k) {
    ring_numbers.push_back(
        {fmt::format("ring of {}, from the limit law", m.ring_sizes[k]), m.ring_to_limit[k], ""});
    ring_numbers.push_back(
        {fmt::format("ring of {}, from the linear gap", m.ring_sizes[k]), m.ring_to_gap[k], ""});
  }
  ring_numbers.push_back({"limit law, from the linear gap", m.limit_to_gap, ""});
  return {
      ClaimResult{
          .id = "fig10-sixteen-blades-continuous",
          .figure = "10",
          .claim = "16 blades are close enough to behave as a continuous disk; 4 blades are "
                   "clearly different.",
          .measure = "Relative rms deviation of the disk's radial displacement over 0.3 s at 6000 "
                     "rpm (the Fig. 6c rub data, k_b = 4k/N) from that of 256 blades (the "
                     "continuous limit): 16 below 0.05, 4 above 0.15, 64 below a quarter of 16; "
                     "256 blades still far (above 0.3) from the linear radial gap.",
          .numbers = {{"4 blades", m.blades4, ""},
                      {"16 blades", m.blades16, ""},
                      {"64 blades", m.blades64, ""},
                      {"256 blades, from the ring's limit law", m.blades256_to_limit, ""},
                      {"256 blades, from the linear gap", m.blades256_to_gap, ""}},
          .ours = fmt::format("deviation from 256 blades: {:.3f} (4), {:.3f} (16), {:.4f} (64)",
                              m.blades4, m.blades16, m.blades64),
          .reference = "16 ≈ continuous, 4 different",
          .status = status_of(blades),
          .passed = blades,
          .note = "The blades' limit is not the ring's: a tip's penetration grows by "
                  "rho^2 sin^2(theta) / (2 R_b) off the displacement's direction, so more blades "
                  "touch.",
          .pictures = m.pictures},
      ClaimResult{
          .id = "discrete-rings-limit-law",
          .figure = "10",
          .claim = "(the interaction issue) Rings of N gap elements never match the linear "
                   "radial gap as N grows; show the trend and explain the limit.",
          .measure = "Relative rms deviation of rings of 4-64 elements from the radial gap with "
                     "the N -> infinity law (2k/pi)[rho Delta - c sin Delta] and from the linear "
                     "gap: to the limit below 1e-3 at 64, dividing by over 2.5 per doubling from "
                     "16; to the linear gap above 0.3 for every N.",
          .numbers = ring_numbers,
          .ours = fmt::format("to the limit law {:.3f} (4) ... {:.4f} (64); to the linear gap "
                              "{:.2f}-{:.2f}",
                              m.ring_to_limit[0], m.ring_to_limit[4],
                              *std::min_element(m.ring_to_gap.begin(), m.ring_to_gap.end()),
                              *std::max_element(m.ring_to_gap.begin(), m.ring_to_gap.end())),
          .reference = "closed-form limit law (theory.md §6.3)",
          .status = status_of(rings),
          .passed = rings,
          .note = "",
          .pictures = {}}};
}

}  // namespace rubdyn::validation
