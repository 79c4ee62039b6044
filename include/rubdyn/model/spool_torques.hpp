// The torques about the spin axis that decide a free spool's speed (docs/theory.md §2.10):
// drag against the spin, a drive or windmilling torque as a function of the speed, a prescribed
// torque history, and the interaction elements' own torques. Torques are in the model's
// force·length unit, positive along the spin (+z); speeds in rad/s, times in s.
#pragma once

#include <optional>

#include "rubdyn/core/piecewise_linear.hpp"

namespace rubdyn {

struct SpoolTorques {
  /// Drag a + b Ω + c Ω² (a, b, c ≥ 0; b per rad/s, c per (rad/s)²) against the spin: windage,
  /// bearing and seal drag. It acts while Ω > 0.
  double drag_constant = 0, drag_linear = 0, drag_quadratic = 0;
  /// A torque T(Ω) along the spin, piecewise linear in Ω (rad/s) and held beyond the table: a
  /// drive, or a windmilling torque that crosses zero at the windmilling speed.
  std::optional<PiecewiseLinear> versus_speed;
  /// A torque T(t) along the spin, piecewise linear in t (s) and held beyond the table.
  std::optional<PiecewiseLinear> versus_time;
  /// Whether the interaction elements' torques about the axis (friction, plowing) act on the
  /// spin. Off, they twist the shaft but leave the speed alone.
  bool interactions = true;

  /// The drag torque at Ω (≤ 0 while Ω > 0, 0 at rest).
  double drag(double speed) const;
  /// ∂drag/∂Ω.
  double drag_slope(double speed) const;
};

/// A spool whose speed follows from the torques on it: Ω(0) (rad/s, ≥ 0) and the torques.
struct FreeSpin {
  double initial_speed = 0;
  SpoolTorques torques;
  /// A node (position) on the spool, whose torsion block is the spool; default: the first
  /// unbalanced node, else the first force element's node, else node 0.
  std::optional<long> spool_node;
};

}  // namespace rubdyn
