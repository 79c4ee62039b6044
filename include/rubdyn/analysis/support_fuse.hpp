// The drop of a support fuse that has failed (elements/spring_damper.hpp, SupportFuse;
// theory.md §2.7). The intact support stays in the linear matrices; from the failure at t_f
// this force element takes away (1 − r) ρ(t) of its force, ρ = (t − t_f)/T held in [0, 1] (a
// step for T = 0):
//   g = (1 − r) ρ(t) (K_s q + C_s q̇)   on the support's DOFs,
// so that the support carries 1 − (1 − r) ρ(t) of K_s q + C_s q̇: from all of it to r of it.
#pragma once

#include <functional>
#include <string>
#include <vector>

#include "rubdyn/elements/spring_damper.hpp"
#include "rubdyn/interaction/force_element.hpp"

namespace rubdyn {

class SupportFuseDrop final : public ForceElement {
 public:
  /// `support` must have a fuse; `failure` is t_f (s). Only the support's DOFs for which
  /// `integrated` is true are kept (a fixed DOF, or a block at rest, never moves).
  SupportFuseDrop(std::string name, const SpringDamper& support, double failure,
                  const std::function<bool(Index)>& integrated);
  std::string_view kind() const override { return "support_fuse"; }
  int contact_points() const override { return 0; }
  std::vector<double> breakpoints() const override;
  /// The share of the support's coefficients left at t: 1 − (1 − r) ρ(t).
  double remaining(double t) const;
  double failure_time() const { return failure_; }

 private:
  // `positions`: the kept DOFs among the support's own (6 per node).
  SupportFuseDrop(std::string name, const SpringDamper& support, double failure,
                  const std::vector<Index>& positions);
  void do_evaluate(const KinematicState& state, const Vector& q, const Vector& qdot,
                   ForceContribution& out) const override;
  Matrix stiffness_, damping_;    // K_s, C_s on the kept DOFs
  double failure_, time_, lost_;  // t_f, T, 1 − r
};

}  // namespace rubdyn
