// Dry-friction backward whirl (rolling) of a Jeffcott rotor in the radial gap with slip =
// "surface", against its closed form (docs/theory.md §6.2.1; Black 1968, Crandall 1990, Jiang &
// Ulbrich 2007). A steady circular whirl z = r e^{−i|ω|t} in contact (r > g) balances, along e_r
// and e_t,
//   (m ω² − k) r = k_c (r − g),      c |ω| r = μ s k_c (r − g),      s = tanh(v / v_reg),
// with the contact-point slip v = ΩR − |ω| r. Rolling (v = 0) fixes |ω| r = ΩR, hence
//   (k + k_c) r₀² − k_c g r₀ − m (ΩR)² = 0,   ω₀ = ΩR / r₀,   and it needs μ ≥ μ* = c ω₀ / (m ω₀² −
//   k).
// With the regularised law the whirl creeps (v ≈ v_reg atanh(μ*/μ) > 0), but the threshold is μ*
// exactly: creep only lowers |ω|, and μ_needed = c|ω| / (mω² − k) grows as |ω| falls.
#pragma once

#include "rubdyn/analysis/transient_analysis.hpp"
#include "rubdyn/validation/claim.hpp"

namespace rubdyn::validation {

// The annular-rub rotor (ω_n = 316 rad/s, ζ = 0.05, contact frequency √((k + k_c)/m) = 775 rad/s)
// turning slowly, Ω = 7 rad/s, with a contact radius R = 0.01 m ≫ g: the surface speed ΩR = 0.07
// m/s drives a rolling whirl near 496 rad/s, clear of both natural frequencies, so a measured
// frequency tells rolling from free or whip motion. v_reg = 1e-3 ΩR keeps the creep small.
struct WhirlRotor {
  double m = 10, k = 1e6, c = 316.2, g = 1e-4, kc = 5e6;
  double radius = 0.01, spin = 7.0, v_reg = 7e-5;
  double surface_speed() const { return spin * radius; }
};

struct SteadyWhirl {
  double radius = 0, frequency = 0;  ///< r and |ω| (the whirl turns against the spin)
};

/// The circular whirl in contact whose centre moves at `speed` = |ω| r.
SteadyWhirl whirl_at(const WhirlRotor& p, double speed);
SteadyWhirl rolling(const WhirlRotor& p);
/// Friction fraction s = μ_needed / μ that the tangential balance asks for at frequency w.
double friction_needed(const WhirlRotor& p, double w);
/// μ* = friction_needed at the rolling frequency.
double rolling_threshold(const WhirlRotor& p);

/// The creeping steady whirl of the regularised law for μ > μ* (fixed point from rolling);
/// `exists` is false if some iterate needed s ≥ 1 (no steady whirl below the threshold).
struct CreepingWhirl {
  SteadyWhirl whirl;
  bool exists = true;
};
CreepingWhirl creeping(const WhirlRotor& p, double mu);

struct WhirlRun {
  TransientResult::Status status{};
  double frequency = 0;  ///< mean dφ/dt of ux + i uy over the window (rad/s)
  double r_min = 1e300, r_max = 0;
  double r_first = 0, r_last = 0, window = 0;     ///< radius at the window's ends, its length
  int backward = 0, in_contact = 0, samples = 0;  ///< over the window
  double last_contact = -1;                       ///< time of the last sample in contact
};

/// The transient from the same kick for every μ: on the rolling radius with the rolling velocity
/// ΩR, backward; no unbalance; Newmark at h = 5e-5 s over 0.4 s, the window [0.2, 0.4] s.
WhirlRun run_whirl(const WhirlRotor& p, double mu);

/// Sustained rolling at μ > μ*: backward and in contact throughout the window, circular, at the
/// creeping closed form (1e-3 in frequency, 1e-4 in radius) and at the rolling ω₀ to 2e-3.
bool is_sustained(const WhirlRotor& p, double mu, const WhirlRun& w);
/// Collapse at μ < μ*: no contact in the window, the free damped rotor's backward whirl at ω_d
/// (1e-3), decaying as e^{−(c/2m)Δt} (2 %), far inside g.
bool has_collapsed(const WhirlRotor& p, const WhirlRun& w);

struct BackwardWhirlMeasurement {
  double threshold = 0;   ///< μ*
  WhirlRun above, below;  ///< at 1.05 μ* and 0.95 μ*
  SteadyWhirl rolling;
};

BackwardWhirlMeasurement measure_backward_whirl(const ValidationInputs& inputs);

/// "backward-whirl-threshold".
std::vector<ClaimResult> backward_whirl_claims(const BackwardWhirlMeasurement& m);

}  // namespace rubdyn::validation
