#include "rubdyn/validation/paper_fig6_fig8.hpp"

#include <fmt/format.h>

#include <cmath>
#include <complex>

#include "rubdyn/core/units.hpp"
#include "rubdyn/interaction/radial_gap.hpp"
#include "rubdyn/validation/study_runs.hpp"

namespace rubdyn::validation {
namespace {

using Status = TransientResult::Status;

std::string fig_stem(int figure, int rpm) {
  return fmt::format("fig{}_radial_gap_{}rpm", figure, rpm);
}

// The same study with another friction coefficient.
Study with_friction(Study s, double mu) {
  std::get<RadialGapParameters>(s.interactions.front().parameters).friction = PiecewiseLinear(mu);
  s.title += fmt::format(" (mu = {})", mu);
  return s;
}

RadialGapResponse measure(const Study& study, const TransientResult& r) {
  RadialGapResponse out;
  out.status = r.status;
  const Matrix& d = r.probe_displacement[0];
  std::complex<double> sync = 0;
  double mean_square = 0;
  int n = 0;
  for (Index k = 0; k < d.rows(); ++k) {
    const auto i = static_cast<std::size_t>(k);
    out.peak = std::max(out.peak, std::hypot(d(k, 0), d(k, 1)));
    out.max_penetration = std::max(out.max_penetration, r.interactions[0].max_penetration[i]);
    if (r.time[i] < study.transient.duration - 0.25) continue;
    // 1× per rev component: the mean of z e^{−iψ}; the rest of mean |z|² is asynchronous.
    const std::complex<double> z(d(k, 0), d(k, 1));
    sync += z * std::polar(1.0, -r.angle[i]);
    mean_square += std::norm(z);
    ++n;
  }
  if (n > 0) out.asynchronous = 1.0 - std::norm(sync / double(n)) / (mean_square / n);
  return out;
}

RadialGapResponse simulate_and_measure(const Study& study) {
  return measure(study, simulate(study));
}

// The same, with the run's pictures.
RadialGapResponse simulate_and_draw(const ValidationInputs& inputs, const Study& study,
                                    const std::string& stem, std::vector<std::string>& pictures) {
  const TransientResult r = simulate(study);
  for (std::string& p : run_pictures(inputs, study, r, stem)) pictures.push_back(std::move(p));
  return measure(study, r);
}

}  // namespace

Fig6Measurement measure_fig6(const ValidationInputs& inputs) {
  Fig6Measurement m;
  for (std::size_t i = 0; i < 4; ++i) {
    const std::string stem = fig_stem(6, 2000 * static_cast<int>(i + 1));
    m.at[i] = simulate_and_draw(inputs, read_example_study(inputs, "paper/" + stem + ".toml"), stem,
                                m.pictures);
  }
  return m;
}

std::vector<ClaimResult> fig6_claims(const Fig6Measurement& m) {
  bool bounded = true;  // contained: no divergence, the study's 20 in limit is never reached
  for (const RadialGapResponse& r : m.at) bounded = bounded && r.status == Status::Completed;
  bool largest = true;
  for (std::size_t k = 0; k < 3; ++k) largest = largest && m.at[3].peak > m.at[k].peak;
  const bool passed = bounded && largest;
  std::vector<ClaimNumber> peaks, penetrations;
  for (std::size_t i = 0; i < 4; ++i) {
    const int rpm = 2000 * static_cast<int>(i + 1);
    peaks.push_back({fmt::format("peak, {} rpm", rpm), m.at[i].peak, "in"});
    penetrations.push_back(
        {fmt::format("max penetration, {} rpm", rpm), m.at[i].max_penetration, "in"});
  }
  // Within the casing: 2000 rpm penetrates less than half the clearance, 8000 more than it.
  const bool finding = m.at[0].max_penetration < 0.5 * 0.2 && m.at[3].max_penetration > 0.2;
  return {
      ClaimResult{.id = "fig6-largest-at-8000",
                  .figure = "6",
                  .claim = "Without friction the orbits are contained, and largest at 8000 RPM.",
                  .measure =
                      "Largest radial displacement of the disk over each 0.5 s run; contained: "
                      "the run completes without reaching the study's 20 in limit.",
                  .numbers = peaks,
                  .ours = fmt::format("peaks {:.3f} / {:.3f} / {:.3f} / {:.3f} in", m.at[0].peak,
                                      m.at[1].peak, m.at[2].peak, m.at[3].peak),
                  .reference = "bounded, largest at 8000 rpm",
                  .status = status_of(passed),
                  .passed = passed,
                  .note = "2 % structural damping assumed (the paper gives none).",
                  .pictures = m.pictures},
      ClaimResult{
          .id = "fig6-within-casing",
          .figure = "6",
          .claim = "The orbits are contained by the casing (within the 0.2 in clearance).",
          .measure = "Largest penetration of the disk into the casing spring. Check (our "
                     "finding): below half the clearance at 2000 rpm, beyond it at 8000 rpm.",
          .numbers = penetrations,
          .ours = fmt::format("penetration {:.3f} / {:.3f} / {:.3f} / {:.3f} in",
                              m.at[0].max_penetration, m.at[1].max_penetration,
                              m.at[2].max_penetration, m.at[3].max_penetration),
          .reference = "within the casing",
          .status = ClaimStatus::NotReproduced,
          .passed = finding,
          .note = "Holds at 2000 rpm only: the linear casing spring k = 5e5 lbf/in lets the disk "
                  "penetrate by an amount of its own order above it (the paper's rotor is "
                  "stiffer than its casing springs; ours is not).",
          .pictures = {}}};
}

Fig8Measurement measure_fig8(const ValidationInputs& inputs) {
  Fig8Measurement m;
  const std::string stem = fig_stem(7, 6000);
  const Study base = read_example_study(inputs, "paper/" + stem + ".toml");
  for (std::size_t i = 0; i < m.friction.size(); ++i) {
    const Study s = with_friction(base, m.friction[i]);
    m.at[i] = i + 1 == m.friction.size()
                  ? simulate_and_draw(inputs, s, stem + "_mu0.02", m.pictures)
                  : simulate_and_measure(s);
  }
  m.paper = simulate_and_draw(inputs, base, stem, m.pictures);  // μ = 0.1, as committed

  // Threshold of irregular motion: the asynchronous share passes 1/2.
  double regular = 0.01, irregular = 0.02;
  for (int i = 0; i < 4; ++i) {
    const double mu = 0.5 * (regular + irregular);
    const RadialGapResponse r = simulate_and_measure(with_friction(base, mu));
    (r.status == Status::Completed && r.asynchronous < 0.5 ? regular : irregular) = mu;
  }
  // Threshold of unbounded growth.
  double bounded = 0.02, unbounded = 0.1;
  for (int i = 0; i < 6; ++i) {
    const double mu = 0.5 * (bounded + unbounded);
    (simulate_and_measure(with_friction(base, mu)).status == Status::Completed ? bounded
                                                                               : unbounded) = mu;
  }
  m.regular = regular;
  m.irregular = irregular;
  m.bounded = bounded;
  m.unbounded = unbounded;
  return m;
}

std::vector<ClaimResult> fig8_claims(const Fig8Measurement& m) {
  const auto& r = m.at;
  bool completed = true;
  for (const RadialGapResponse& x : r) completed = completed && x.status == Status::Completed;
  const bool passed =
      completed && r[1].asynchronous < r[0].asynchronous && r[2].asynchronous < r[0].asynchronous &&
      r[3].asynchronous > 5 * r[0].asynchronous && m.paper.status == Status::Diverged &&
      m.irregular < m.bounded && m.unbounded - m.bounded < 0.002 && m.unbounded < 0.1;
  std::vector<ClaimNumber> numbers;
  for (std::size_t i = 0; i < r.size(); ++i)
    numbers.push_back(
        {fmt::format("asynchronous share, mu = {}", m.friction[i]), r[i].asynchronous, ""});
  numbers.push_back({"irregular from mu (lower bracket)", m.regular, ""});
  numbers.push_back({"irregular from mu (upper bracket)", m.irregular, ""});
  numbers.push_back({"unbounded from mu (lower bracket)", m.bounded, ""});
  numbers.push_back({"unbounded from mu (upper bracket)", m.unbounded, ""});
  return {ClaimResult{
      .id = "fig8-less-regular-with-friction",
      .figure = "7-8",
      .claim = "With friction (mu = 0.1) the motion is less regular than without friction.",
      .measure = "At 6000 rpm, the share of the disk's mean square displacement away from 1x per "
                 "rev over the last 0.25 s, against mu; thresholds by bisection (irregular: the "
                 "share passes 1/2; unbounded: the run diverges). Check (our finding): mu = "
                 "0.005 and 0.01 below mu = 0, 0.02 above 5 times it, mu = 0.1 diverges, "
                 "irregular below the unbounded threshold, which lies below 0.1.",
      .numbers = numbers,
      .ours = fmt::format("share {:.3f} (mu 0) / {:.3f} (0.01) / {:.3f} (0.02); irregular from "
                          "{:.4f}, unbounded from {:.4f}",
                          r[0].asynchronous, r[2].asynchronous, r[3].asynchronous, m.irregular,
                          m.unbounded),
      .reference = "less regular at mu = 0.1",
      .status = ClaimStatus::NotReproduced,
      .passed = passed,
      .note = fmt::format(
          "Hinges on friction vs damping: small friction damps the start transient's free whirl "
          "(more regular than without friction); above mu = {:.4f}-{:.4f} a backward whirl takes "
          "over (irregular), and above mu = {:.4f}-{:.4f} it grows without bound on the linear "
          "casing spring (docs/theory.md §8.1), so the paper's mu = 0.1 diverges for our stand-in.",
          m.regular, m.irregular, m.bounded, m.unbounded),
      .pictures = m.pictures}};
}

}  // namespace rubdyn::validation
