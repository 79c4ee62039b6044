// The rotor as a SecondOrderSystem for the time integrators: M q̈ + (C + Ω G) q̇ + (K + Ω̇ Kst) q
// = f(t) + f_nl, with Ω(t) from a speed profile, unbalance and constant loads, and nonlinear
// force elements (SPEC §2–§3).
#pragma once

#include <memory>
#include <vector>

#include "rubdyn/analysis/linear_system.hpp"
#include "rubdyn/interaction/force_element.hpp"
#include "rubdyn/model/loads.hpp"
#include "rubdyn/model/speed_profile.hpp"
#include "rubdyn/solvers/second_order_system.hpp"

namespace rubdyn {

class RotorTransientSystem final : public SecondOrderSystem {
 public:
  RotorTransientSystem(const LinearRotorSystem& linear, SpeedProfile speed, LoadSet loads,
                       std::vector<std::shared_ptr<const ForceElement>> forces);

  Index size() const override { return linear_.size(); }
  const SparseMatrix& mass() const override { return linear_.mass; }
  const SparseMatrix& damping() const override { return linear_.damping; }
  const SparseMatrix& varying_damping() const override { return linear_.gyroscopic; }
  const SparseMatrix& stiffness() const override { return linear_.stiffness; }
  const SparseMatrix& varying_stiffness() const override { return linear_.spin_acceleration; }
  double damping_scale(double t) const override { return speed_.speed(t); }
  double stiffness_scale(double t) const override { return speed_.acceleration(t); }
  void external_force(double t, Vector& force) const override;
  bool add_nonlinear_force(double t, const Vector& q, const Vector& qdot, Vector& force,
                           NonlinearTangent* tangent) const override;
  bool nonlinear() const override { return !forces_.empty(); }
  std::vector<std::pair<Index, Index>> nonlinear_pattern() const override;
  std::vector<double> breakpoints() const override;

  KinematicState kinematics(double t) const;
  const SpeedProfile& speed() const { return speed_; }
  const LoadSet& loads() const { return loads_; }
  /// The constant part of f (gravity and nodal loads).
  const Vector& constant_force() const { return constant_; }
  const std::vector<std::shared_ptr<const ForceElement>>& forces() const { return forces_; }

 private:
  const LinearRotorSystem& linear_;
  SpeedProfile speed_;
  LoadSet loads_;
  std::vector<std::shared_ptr<const ForceElement>> forces_;
  Vector constant_;
};

}  // namespace rubdyn
