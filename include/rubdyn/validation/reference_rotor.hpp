// The paper's Fig. 4 on the reference rotor of theory.md §8.1
// (examples/reference_rotor/rotor.toml): its first forward critical speed must be close to the
// paper's 3000 rpm, below the Euler–Bernoulli hand estimate of ~3070 rpm (shear and rotary
// inertia soften it).
#pragma once

#include <cmath>

#include "rubdyn/analysis/campbell.hpp"
#include "rubdyn/validation/claim.hpp"

namespace rubdyn::validation {

struct Criticals {
  double forward_rpm = NAN, backward_rpm = NAN;
  CampbellResult campbell;
};

/// The first critical speeds from a Campbell diagram (4 modes) over n speeds in [lo, hi] rpm.
Criticals first_critical_speeds(const RotorModel& model, double lo = 0, double hi = 6000,
                                int n = 21);

struct Fig4Measurement {
  Criticals criticals;
  std::vector<std::string> pictures;
};

Fig4Measurement measure_fig4(const ValidationInputs& inputs);

/// "fig4-first-critical-near-3000".
std::vector<ClaimResult> fig4_claims(const Fig4Measurement& m);

}  // namespace rubdyn::validation
