#include "rubdyn/validation/paper_fig3.hpp"

#include <fmt/format.h>

#include <algorithm>
#include <cmath>

#include "rubdyn/validation/study_runs.hpp"

namespace rubdyn::validation {
namespace {

constexpr std::array<int, 3> kRingSizes = {4, 8, 32};

Fig3Response respond(const ValidationInputs& inputs, const std::string& stem,
                     std::vector<std::string>& pictures) {
  const Study study = read_example_study(inputs, "paper/" + stem + ".toml");
  const TransientResult r = simulate(study);
  Fig3Response out;
  out.status = r.status;
  out.time = r.time;
  out.radius = radial_history(r);
  for (std::size_t k = 0; k < out.radius.size(); ++k) {
    out.peak = std::max(out.peak, out.radius[k]);
    if (out.first_contact < 0 && r.interactions[0].contacts[k] > 0) out.first_contact = r.time[k];
    if (k > 0) out.total_variation += std::abs(out.radius[k] - out.radius[k - 1]);
  }
  for (std::string& p : run_pictures(inputs, study, r, stem)) pictures.push_back(std::move(p));
  return out;
}

}  // namespace

Fig3Measurement measure_fig3(const ValidationInputs& inputs) {
  Fig3Measurement m;
  m.gap = respond(inputs, "fig3_radial_gap", m.pictures);
  for (std::size_t i = 0; i < 3; ++i)
    m.rings[i] = respond(inputs, fmt::format("fig3_ring_{}", kRingSizes[i]), m.pictures);
  m.same_times = std::all_of(m.rings.begin(), m.rings.end(), [&](const Fig3Response& r) {
    return r.radius.size() == m.gap.radius.size();
  });
  if (!m.same_times) return m;
  m.first_contact = m.gap.first_contact;
  for (const Fig3Response& r : m.rings)
    m.first_contact = std::min(m.first_contact, r.first_contact);
  for (std::size_t i = 0; i < 3; ++i) {
    const Fig3Response& r = m.rings[i];
    double s = 0, worst = 0;
    for (std::size_t k = 0; k < r.radius.size(); ++k) {
      const double d = r.radius[k] - m.gap.radius[k];
      s += d * d;
      worst = std::max(worst, std::abs(d));
      if (m.gap.time[k] < m.first_contact && d != 0) ++m.differing_before_contact;
    }
    m.rms_deviation[i] = std::sqrt(s / static_cast<double>(r.radius.size()));
    m.max_deviation[i] = worst;
  }
  return m;
}

std::vector<ClaimResult> fig3_claims(const Fig3Measurement& m) {
  const auto& [r4, r8, r32] = m.rings;
  bool completed = m.gap.status == TransientResult::Status::Completed;
  for (const Fig3Response& r : m.rings)
    completed = completed && r.status == TransientResult::Status::Completed;
  // Identical until first contact (the same linear system and steps, no casing force before the
  // gap closes: exactly equal); 8 and 32 larger by less than 10 %; the ring of 4 oscillates more
  // (total variation 1.1 times any other); the calibration: 0.05 in overshoot to 0.01 in.
  const bool identical = m.same_times && m.first_contact > 0 && m.differing_before_contact == 0;
  const bool calibrated = std::abs(m.gap.peak - 0.4 - 0.05) <= 0.01;
  bool larger = true;
  for (const Fig3Response* r : {&r8, &r32})
    larger = larger && r->peak > m.gap.peak && r->peak < 1.10 * m.gap.peak;
  bool oscillates = true;
  for (const Fig3Response* r : {&m.gap, &r8, &r32})
    oscillates = oscillates && r4.total_variation > 1.1 * r->total_variation;
  const bool follows = completed && identical && calibrated && larger && oscillates;

  ClaimResult a{
      .id = "fig3-rings-follow-gap",
      .figure = "3",
      .claim =
          "The radial gap and the rings of 4, 8 and 32 gap elements give identical responses until "
          "first contact; the rings of 8 and 32 follow the gap's trajectory with slightly larger "
          "amplitude; the ring of 4 oscillates more.",
      .measure =
          "Radial displacement of the disk over the 1 s spin-down: equality sample by sample "
          "before "
          "the first contact; peaks (8 and 32 above the gap by less than 10 %); total variation "
          "Σ|Δr| (4 above 1.1 times every other). Calibration: the gap's overshoot 0.05 ± 0.01 in.",
      .numbers = {{"first contact", m.first_contact, "s"},
                  {"samples differing before contact", double(m.differing_before_contact), ""},
                  {"peak, radial gap", m.gap.peak, "in"},
                  {"peak, ring of 4", r4.peak, "in"},
                  {"peak, ring of 8", r8.peak, "in"},
                  {"peak, ring of 32", r32.peak, "in"},
                  {"total variation, radial gap", m.gap.total_variation, "in"},
                  {"total variation, ring of 4", r4.total_variation, "in"},
                  {"total variation, ring of 8", r8.total_variation, "in"},
                  {"total variation, ring of 32", r32.total_variation, "in"}},
      .ours =
          fmt::format("peaks {:.3f} (gap) / {:.3f} / {:.3f} / {:.3f} in; variation of 4: {:.1f} in",
                      m.gap.peak, r4.peak, r8.peak, r32.peak, r4.total_variation),
      .reference =
          "identical before contact; gap overshoot 0.05 in (calibrated); 8, 32 slightly "
          "above",
      .status = status_of(follows),
      .passed = follows,
      .note =
          "First contact at 15 ms (the paper's 0.08 s): our sudden unbalance loads the rotor "
          "at once.",
      .pictures = m.pictures};

  // "4 deviates most" does not hold on the radius: the matching KA = 4k/N is exact only at zero
  // opening; with 0.4 in, many-element rings tend to a softer law ∝ δ^1.5 (theory.md §6.3).
  const bool finding = m.same_times && m.rms_deviation[0] < m.rms_deviation[1] &&
                       m.rms_deviation[0] < m.rms_deviation[2] &&
                       m.max_deviation[0] < m.max_deviation[2];
  ClaimResult b{
      .id = "fig3-four-deviates-most",
      .figure = "3",
      .claim = "The ring of 4 elements deviates most from the radial gap.",
      .measure =
          "RMS and largest deviation of each ring's radial displacement from the gap's over the "
          "run. "
          "Check (our finding): the ring of 4 deviates least in RMS and less than 32 at worst.",
      .numbers = {{"rms deviation, ring of 4", m.rms_deviation[0], "in"},
                  {"rms deviation, ring of 8", m.rms_deviation[1], "in"},
                  {"rms deviation, ring of 32", m.rms_deviation[2], "in"},
                  {"largest deviation, ring of 4", m.max_deviation[0], "in"},
                  {"largest deviation, ring of 8", m.max_deviation[1], "in"},
                  {"largest deviation, ring of 32", m.max_deviation[2], "in"}},
      .ours = fmt::format("rms deviation {:.3f} (4) / {:.3f} (8) / {:.3f} (32) in",
                          m.rms_deviation[0], m.rms_deviation[1], m.rms_deviation[2]),
      .reference = "4 deviates most",
      .status = ClaimStatus::NotReproduced,
      .passed = finding,
      .note =
          "Hinges on KA = 4k/N, exact only at zero opening (theory.md §6.3): with the 0.4 in "
          "opening, "
          "rings of many elements tend to a softer law ∝ δ^1.5, not to the gap, so 8 and 32 settle "
          "on "
          "a deeper, phase-shifted orbit while the 4-element ring's stiff faces keep it nearer the "
          "gap's radius.",
      .pictures = m.pictures};
  return {a, b};
}

}  // namespace rubdyn::validation
