// Rings of N gap elements and bladed disks of N blades as N grows, against the continuous radial
// gap (the interaction issue: "show the trend and explain the limit"; the paper's Fig. 10). With
// KA = 4k/N (k_b for blades), matched "for a zero gap condition", the N → ∞ limit of the elements
// in contact at a displacement ρ beyond the opening c is not k (ρ − c) but (theory.md §6.3)
//   F(ρ) = (2k/π) [ρ Δ − c sin Δ],  Δ = arccos(c/ρ),
// softer at first contact (∝ δ^1.5) and k ρ − 4kc/π at large ρ. Run: the reference rotor at 6000
// rpm, clearance 0.2 in, k = 5e5 lbf/in, μ = 0, 2 % damping
// (examples/paper/fig6_radial_gap_6000rpm.toml), 0.3 s; measure: rms of the difference of the
// disk's radial displacement over the run, relative to the reference's rms radius.
#pragma once

#include <array>

#include "rubdyn/validation/claim.hpp"

namespace rubdyn::validation {

struct DiscreteLimitMeasurement {
  int incomplete_runs = 0;  ///< runs that did not complete (none expected)
  std::array<int, 5> ring_sizes{4, 8, 16, 32, 64};
  std::array<double, 5> ring_to_limit{}, ring_to_gap{};  ///< relative rms deviations
  double limit_to_gap = 0;
  double blades4 = 0, blades16 = 0, blades64 = 0;  ///< deviation from 256 blades
  double blades256_to_limit = 0, blades256_to_gap = 0;
  std::vector<std::string> pictures;
};

/// 12 runs of 0.3 s (the linear gap and the limit law once for both comparisons).
DiscreteLimitMeasurement measure_discrete_limit(const ValidationInputs& inputs);

/// "fig10-sixteen-blades-continuous" and "discrete-rings-limit-law".
std::vector<ClaimResult> discrete_limit_claims(const DiscreteLimitMeasurement& m);

}  // namespace rubdyn::validation
