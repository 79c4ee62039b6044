// Implicit time integration of a SecondOrderSystem by the generalized-α family (Chung & Hulbert
// 1993), which holds Newmark's average acceleration (α_m = α_f = 0, β = ¼, γ = ½) and HHT-α
// (Hilber, Hughes & Taylor 1977: α_m = 0, α_f = −α) as special cases. Each step solves the full
// nonlinear residual by Newton's method with the analytic tangent; steps can be adaptive, and a
// step whose Newton iteration fails is retried shorter (recoverable failure).
#pragma once

#include <functional>
#include <memory>
#include <string>

#include "rubdyn/solvers/second_order_system.hpp"

namespace rubdyn {

struct TimeScheme {
  std::string name;
  double alpha_m = 0, alpha_f = 0, beta = 0.25, gamma = 0.5;

  static TimeScheme newmark_average_acceleration();
  /// HHT-α with α ∈ [−1/3, 0] (0 is Newmark's average acceleration).
  static TimeScheme hht(double alpha);
  /// Generalized-α with high-frequency spectral radius ρ∞ ∈ [0, 1].
  static TimeScheme generalized_alpha(double rho_infinity);
};

struct StepControl {
  double time_step = 1e-4;  ///< h (s): fixed step, or the first step if adaptive
  bool adaptive = false;
  double relative_tolerance = 1e-4;  ///< local error / displacement, adaptive only
  double absolute_tolerance = 0;     ///< local error floor (length unit), adaptive only
  double min_step = 1e-12;           ///< s; below it a failing step is fatal
  double max_step = 1e300;           ///< s
  int max_newton_iterations = 25;
  double newton_tolerance = 1e-10;  ///< residual relative to the force scale
  int max_step_halvings = 12;       ///< per step, when Newton fails
  /// Systems up to this many DOFs use dense matrices (an explicit inverse of the iteration
  /// matrix); larger ones sparse LU. Measured crossover on this machine: about 60-80 DOFs.
  Index dense_limit = 60;
  /// While a force element's tangent touches few DOFs P, each Newton iteration updates the
  /// linear part's factorisation by a p×p matrix (Woodbury) instead of factorising J whole
  /// (dense and sparse paths). False factorises J whole: slower, the same solution.
  bool low_rank_updates = true;
};

struct IntegratorState {
  double time = 0;
  Vector q, v, a;  ///< displacement, velocity, acceleration
};

struct IntegrationStats {
  long steps = 0;              ///< accepted steps
  long newton_iterations = 0;  ///< linear solves in Newton iterations
  long rejected_steps = 0;     ///< steps redone shorter (error too large or Newton failed)
  long factorizations = 0;     ///< full factorisations of the iteration matrix
  long low_rank_updates = 0;   ///< p×p updates for a tangent on few DOFs (dense path)
};

struct IntegrationReport {
  enum class Status { Completed, Stopped, Failed };
  Status status = Status::Completed;
  std::string message;  ///< why it stopped or failed
  IntegrationStats stats;
};

class GeneralizedAlphaIntegrator {
 public:
  GeneralizedAlphaIntegrator(const SecondOrderSystem& system, TimeScheme scheme,
                             StepControl control);
  ~GeneralizedAlphaIntegrator();

  /// The state at t0 with a₀ from equilibrium M a₀ = f + g − C q̇₀ − K q₀.
  IntegratorState initial_state(double t0, Vector q0, Vector v0) const;

  /// Advances `state` to t_end. After each accepted step `observer` is called; returning false
  /// stops the run (Status::Stopped). On failure `state` holds the last accepted step.
  IntegrationReport integrate(IntegratorState& state, double t_end,
                              const std::function<bool(const IntegratorState&)>& observer);

  const TimeScheme& scheme() const { return scheme_; }

 private:
  class Impl;
  const SecondOrderSystem& system_;
  TimeScheme scheme_;
  StepControl control_;
  std::unique_ptr<Impl> impl_;
};

}  // namespace rubdyn
