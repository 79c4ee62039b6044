// The normal force law of a contact (theory.md §6.1): the force N a contact exerts against its
// penetration δ > 0 (length) and the penetration's rate δ̇ (length/s). An elastic part, k δᵉ
// (e = 1: linear, today's law; e = 3/2: Hertz) or a force–penetration table (as NLRGAP's
// TABK < 0), plus a viscous part c δ̇ (Kelvin–Voigt). The sum is floored at 0: a contact pushes
// and never pulls, so a contact separating fast enough that c δ̇ < −(elastic part) exerts none.
#pragma once

#include <cmath>
#include <optional>
#include <string_view>

#include "rubdyn/core/piecewise_linear.hpp"

namespace rubdyn {

struct ContactLaw {
  double stiffness = 0;                  ///< k (force/lengthᵉ), used without a table
  double exponent = 1;                   ///< e ≥ 1: N_e = k δᵉ
  std::optional<PiecewiseLinear> table;  ///< N_e(δ), force vs penetration from (0, 0)
  double damping = 0;                    ///< c (force·s/length)

  struct Value {
    double force = 0;          ///< N ≥ 0 (force)
    double elastic = 0;        ///< N_e, its elastic part (force)
    double d_penetration = 0;  ///< ∂N/∂δ (force/length)
    double d_rate = 0;         ///< ∂N/∂δ̇ (force·s/length)
    /// Power the law takes from the motion beyond the elastic part's, (N − N_e) δ̇ ≥ 0
    /// (force·length/s): c δ̇² while it pushes, −N_e δ̇ while floored (the elastic energy left
    /// in the contact when it lets go, which it never gives back).
    double dissipated_power = 0;
  };
  /// N at a penetration δ > 0 and rate δ̇.
  Value at(double penetration, double rate) const;
  /// The elastic part's energy ∫₀^δ N_e (force·length) at δ ≥ 0 (0 for δ ≤ 0).
  double potential(double penetration) const;
  /// ModelError naming `element` unless k > 0 (or a table), e ≥ 1 and c ≥ 0 are finite.
  void check(std::string_view element) const;
};

// Inline: evaluated for every blade tip in contact at every Newton iteration.
inline ContactLaw::Value ContactLaw::at(double penetration, double rate) const {
  Value v;
  double slope = 0;
  if (table) {
    v.elastic = (*table)(penetration);
    slope = table->slope(penetration);
  } else if (exponent == 1) {  // the linear law exactly, without a pow
    v.elastic = stiffness * penetration;
    slope = stiffness;
  } else {
    const double power = std::pow(penetration, exponent - 1);
    v.elastic = stiffness * power * penetration;
    slope = exponent * stiffness * power;
  }
  const double total = v.elastic + damping * rate;
  // Separating faster than the law can follow (c δ̇ < −N_e < 0): no force, and the elastic
  // energy it would have given back is lost to the motion at the rate −N_e δ̇.
  if (!(total > 0)) return {0, v.elastic, 0, 0, -v.elastic * rate};
  v.force = total;
  v.d_penetration = slope;
  v.d_rate = damping;
  v.dissipated_power = damping * rate * rate;
  return v;
}

}  // namespace rubdyn
