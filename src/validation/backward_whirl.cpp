#include "rubdyn/validation/backward_whirl.hpp"

#include <fmt/format.h>

#include <cmath>
#include <complex>

#include "rubdyn/interaction/radial_gap.hpp"
#include "rubdyn/study/run.hpp"
#include "rubdyn/validation/reference_models.hpp"

namespace rubdyn::validation {

SteadyWhirl whirl_at(const WhirlRotor& p, double speed) {
  // Radial balance with |ω| = speed / r: (k + k_c) r² − k_c g r − m speed² = 0.
  const double a = p.k + p.kc, b = p.kc * p.g;
  const double r = (b + std::sqrt(b * b + 4 * a * p.m * speed * speed)) / (2 * a);
  return {r, speed / r};
}

SteadyWhirl rolling(const WhirlRotor& p) { return whirl_at(p, p.surface_speed()); }

double friction_needed(const WhirlRotor& p, double w) { return p.c * w / (p.m * w * w - p.k); }

double rolling_threshold(const WhirlRotor& p) { return friction_needed(p, rolling(p).frequency); }

CreepingWhirl creeping(const WhirlRotor& p, double mu) {
  // v = v_reg atanh(μ_needed / μ) and |ω| r = ΩR − v, by fixed-point iteration from rolling
  // (v/ΩR ~ 1e-3, so it contracts fast).
  CreepingWhirl out{rolling(p), true};
  for (int i = 0; i < 50; ++i) {
    const double s = friction_needed(p, out.whirl.frequency) / mu;
    out.exists = out.exists && s < 1.0;
    out.whirl = whirl_at(p, p.surface_speed() - p.v_reg * std::atanh(s));
  }
  return out;
}

WhirlRun run_whirl(const WhirlRotor& p, double mu) {
  Study study;
  study.title = "backward whirl in a radial gap";
  study.model = std::make_shared<const RotorModel>(disk_on_springs(p.m, 0.02, 0.01, p.k, p.c, 1e6));
  const Index dofs = study.model->dof_count();
  RadialGapParameters gp;
  gp.clearance = p.g;
  gp.stiffness = p.kc;
  gp.friction = PiecewiseLinear(mu);
  gp.slip = RadialGapParameters::Slip::Surface;
  gp.radius = p.radius;
  gp.regularization_velocity = p.v_reg;
  study.speed = SpeedProfile::constant(p.spin);
  study.interactions = {{"casing", study.model->nodes()[0].id, std::nullopt, gp}};
  // Newmark at h = 5e-5 s: ω₀h = 0.025, period error (ω₀h)²/12 = 5e-5. The window [0.2, 0.4] s
  // starts after 3 decay times 2m/c of the rotor.
  TransientSettings& t = study.transient;
  t.duration = 0.4;
  t.control.time_step = 5e-5;
  t.probe_nodes = {0};
  t.initial = TransientSettings::Initial::Given;
  t.q0 = Vector::Zero(dofs);
  t.v0 = Vector::Zero(dofs);
  const SteadyWhirl start = rolling(p);
  t.q0[global_dof(0, Dof::Ux)] = start.radius;
  t.v0[global_dof(0, Dof::Uy)] = -p.surface_speed();  // backward: −y at +x while Ω > 0
  const TransientResult r = run(study);

  WhirlRun out;
  out.status = r.status;
  const Matrix& u = r.probe_displacement[0];
  const Matrix& v = r.probe_velocity[0];
  const std::vector<int>& contacts = r.interactions[0].contacts;
  double phase = 0, t_first = -1, t_last = -1;
  for (std::size_t i = 0; i < r.time.size(); ++i) {
    const auto row = static_cast<Index>(i);
    if (contacts[i] > 0) out.last_contact = r.time[i];
    if (r.time[i] < 0.2) continue;
    const std::complex<double> z(u(row, 0), u(row, 1));
    if (t_first < 0) {
      t_first = r.time[i];
      out.r_first = std::abs(z);
    } else {  // one step turns the orbit by ≈ 0.025 rad, so the increments unwrap safely
      phase += std::arg(z * std::conj(std::complex<double>(u(row - 1, 0), u(row - 1, 1))));
    }
    t_last = r.time[i];
    out.r_min = std::min(out.r_min, std::abs(z));
    out.r_max = std::max(out.r_max, std::abs(z));
    out.backward += u(row, 0) * v(row, 1) - u(row, 1) * v(row, 0) < 0;  // (u × u̇)_z < 0
    out.in_contact += contacts[i] > 0;
    ++out.samples;
  }
  out.r_last = std::abs(u(u.rows() - 1, 0) + std::complex<double>(0, 1) * u(u.rows() - 1, 1));
  out.window = t_last - t_first;
  out.frequency = phase / out.window;
  return out;
}

bool is_sustained(const WhirlRotor& p, double mu, const WhirlRun& w) {
  const SteadyWhirl roll = rolling(p), creep = creeping(p, mu).whirl;
  return w.status == TransientResult::Status::Completed && w.samples > 1000 &&
         w.backward == w.samples && w.in_contact == w.samples && w.r_min > p.g &&
         std::abs(w.frequency + creep.frequency) <= 1e-3 * creep.frequency &&
         std::abs(w.frequency + roll.frequency) <= 2e-3 * roll.frequency &&
         std::abs(0.5 * (w.r_min + w.r_max) - creep.radius) <= 1e-4 * creep.radius &&
         w.r_max - w.r_min < 1e-4 * creep.radius;
}

bool has_collapsed(const WhirlRotor& p, const WhirlRun& w) {
  const double sigma = p.c / (2 * p.m), wd = std::sqrt(p.k / p.m - sigma * sigma);
  const double decay = std::exp(-sigma * w.window);
  return w.status == TransientResult::Status::Completed && w.samples > 1000 &&
         w.last_contact >= 0.0 && w.last_contact < 0.2 && w.in_contact == 0 &&
         std::abs(w.frequency + wd) <= 1e-3 * wd &&
         std::abs(w.r_last / w.r_first - decay) <= 2e-2 * decay && w.r_max < 0.5 * p.g;
}

BackwardWhirlMeasurement measure_backward_whirl(const ValidationInputs&) {
  const WhirlRotor p;
  BackwardWhirlMeasurement m;
  m.threshold = rolling_threshold(p);
  m.rolling = rolling(p);
  m.above = run_whirl(p, 1.05 * m.threshold);
  m.below = run_whirl(p, 0.95 * m.threshold);
  return m;
}

std::vector<ClaimResult> backward_whirl_claims(const BackwardWhirlMeasurement& m) {
  const WhirlRotor p;
  const bool passed = is_sustained(p, 1.05 * m.threshold, m.above) && has_collapsed(p, m.below);
  return {ClaimResult{
      .id = "backward-whirl-threshold",
      .figure = "Jeffcott dry-friction whirl",
      .claim = "A Jeffcott rotor rolling on the casing (dry-friction backward whirl; Black 1968, "
               "Crandall 1990) sustains the whirl only above mu* = c w0 / (m w0^2 - k), w0 = "
               "Omega R / r0.",
      .measure = "The same backward kick at 1.05 mu* and 0.95 mu*: above, backward and in contact "
                 "throughout [0.2, 0.4] s at the creeping closed form; below, out of contact, "
                 "the free damped rotor's backward whirl.",
      .numbers = {{"mu*", m.threshold, ""},
                  {"rolling frequency w0", m.rolling.frequency, "rad/s"},
                  {"whirl frequency at 1.05 mu*", m.above.frequency, "rad/s"},
                  {"whirl frequency at 0.95 mu*", m.below.frequency, "rad/s"},
                  {"last contact at 0.95 mu*", m.below.last_contact, "s"}},
      .ours = fmt::format("mu* = {:.4f}: {:.1f} rad/s above (w0 {:.1f}), collapsed below ({:.1f} "
                          "rad/s)",
                          m.threshold, m.above.frequency, m.rolling.frequency, m.below.frequency),
      .reference = "closed form mu*, sharp to 5 %",
      .status = status_of(passed),
      .passed = passed,
      .note = "",
      .pictures = {}}};
}

}  // namespace rubdyn::validation
