// Fig. 15: the plowing moment against the gyroscopic moment.
#include <fmt/format.h>

#include <cmath>
#include <complex>
#include <numbers>

#include "rubdyn/validation/plowing.hpp"
#include "rubdyn/validation/study_runs.hpp"

namespace rubdyn::validation {
namespace {

// Over the last 0.5 s. The paper's gyroscopic moment is Ip Ω × tilt rate (docs/theory.md §6.7), the
// opposite of the moment −Ω G q̇ the gyroscopics exert on the disk, which rubdyn records beside
// the interaction's load; the phase is taken against the paper's.
Moments moments(const TransientResult& t) {
  const auto& h = t.interactions.front();
  const Matrix& d = t.probe_displacement[0];
  std::complex<double> cross = 0;
  double pp = 0, gg = 0, rr = 0;
  int n = 0;
  for (Index k = 0; k < h.load.rows(); ++k) {
    if (t.time[static_cast<std::size_t>(k)] < 0.5) continue;
    const std::complex<double> plow(h.load(k, 3), h.load(k, 4)),
        gyro(-h.gyroscopic_moment(k, 0), -h.gyroscopic_moment(k, 1));
    cross += plow * std::conj(gyro);
    pp += std::norm(plow);
    gg += std::norm(gyro);
    rr += d(k, 3) * d(k, 3) + d(k, 4) * d(k, 4);
    ++n;
  }
  return {std::sqrt(pp / gg), std::arg(cross) * 180 / std::numbers::pi, std::sqrt(rr / n)};
}

}  // namespace

Fig15Measurement measure_fig15(const ValidationInputs& inputs) {
  PlowingCase c;
  c.incidence_deg = 30;
  PlowingCase flat = c;
  flat.axial_force = false;
  Fig15Measurement m;
  auto run = [&](const PlowingCase& pc, double d, const std::string& stem) {
    const Study s = plowing_study(inputs, pc, d);
    const TransientResult t = simulate(s);
    if (!stem.empty())
      for (std::string& p : run_pictures(inputs, s, t, stem)) m.pictures.push_back(std::move(p));
    return moments(t);
  };
  m.below = run(c, 1e-4, "fig15_plowing_30deg_D1e-4");
  m.below_flat = run(flat, 1e-4, "");
  m.above = run(c, 1e-3, "fig15_plowing_30deg_D1e-3");
  return m;
}

std::vector<ClaimResult> fig15_claims(const Fig15Measurement& m) {
  const bool below = m.below.ratio < 0.2 && std::abs(m.below.phase) > 170.0 &&
                     m.below.rotation < m.below_flat.rotation;
  const bool above = m.above.ratio < 1.0 && std::abs(m.above.phase) < 30.0;
  const std::string measure =
      "9000 rpm, 30 deg (only then is there an axial part and a plowing moment), 3 % damping, "
      "over the last 0.5 s: rms plowing moment over rms gyroscopic moment (Ip Omega x tilt "
      "rate), the phase between them, the disk's rms tilt with and without the plowing moment.";
  return {
      ClaimResult{
          .id = "fig15-moment-small-and-opposed",
          .figure = "15",
          .claim = "The plowing moment is smaller than the gyroscopic moment and at 180 deg from "
                   "it, so the disk tilts less with it.",
          .measure = measure + " Below the 30 deg onset, D = 1e-4: ratio below 0.2, phase beyond "
                               "170 deg, less tilt than without.",
          .numbers = {{"moment ratio, D = 1e-4", m.below.ratio, ""},
                      {"phase, D = 1e-4", m.below.phase, "deg"},
                      {"rms tilt, D = 1e-4", m.below.rotation, "rad"},
                      {"rms tilt without the plowing moment", m.below_flat.rotation, "rad"}},
          .ours =
              fmt::format("ratio {:.3f}, phase {:.1f} deg, tilt {:.4f} rad (without {:.4f})",
                          m.below.ratio, m.below.phase, m.below.rotation, m.below_flat.rotation),
          .reference = "smaller, at 180 deg",
          .status = status_of(below),
          .passed = below,
          .note = "Below onset the rub is a forward synchronous whirl.",
          .pictures = m.pictures},
      ClaimResult{
          .id = "fig15-always-opposed",
          .figure = "15",
          .claim = "The plowing moment is always at 180 deg from the gyroscopic moment.",
          .measure = measure + " Above the onset, D = 1e-3. Check (our finding): still smaller "
                               "(ratio below 1) but within 30 deg of in phase.",
          .numbers = {{"moment ratio, D = 1e-3", m.above.ratio, ""},
                      {"phase, D = 1e-3", m.above.phase, "deg"}},
          .ours =
              fmt::format("D = 1e-3: ratio {:.3f}, phase {:.1f} deg", m.above.ratio, m.above.phase),
          .reference = "always 180 deg",
          .status = ClaimStatus::NotReproduced,
          .passed = above,
          .note = "Holds only below the onset (5.8e-4 at 30 deg): above it the rub is a backward "
                  "whirl and the plowing moment turns in phase with the gyroscopic one.",
          .pictures = {}}};
}

}  // namespace rubdyn::validation
