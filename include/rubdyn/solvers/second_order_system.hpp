// The operator a time integrator consumes: M q̈ + C(t) q̇ + K(t) q = f(t) + g(q, q̇, t), with
// C(t) = C₀ + c(t) C₁ and K(t) = K₀ + k(t) K₁ (for a rotor c = Ω, C₁ = G, k = Ω̇, K₁ = Kst).
// Knowing the scalars lets the integrator tell when its iteration matrix is unchanged.
//
// Failure protocol between a system (and the force elements it holds) and the integrator:
// - a non-finite force or tangent, or a RecoverableError (core/error.hpp) thrown from
//   add_nonlinear_force, rejects the trial step: the integrator halves it and tries again,
//   up to StepControl::max_step_halvings times, then reports Failed with the reason (at the
//   initial state there is no step to shorten: there it propagates);
// - any other exception is fatal: it propagates out of the integration unchanged.
#pragma once

#include <vector>

#include "rubdyn/core/types.hpp"

namespace rubdyn {

/// Entries of ∂g/∂q and ∂g/∂q̇ (global indices; repeated entries add up).
struct NonlinearTangent {
  std::vector<Eigen::Triplet<double>> d_q, d_qdot;
  void clear() {
    d_q.clear();
    d_qdot.clear();
  }
};

/// How a coupled state enters the step's Newton iteration: a few rank-one terms of the
/// iteration matrix. Term k moves the residual by (1 − α_f) s_k δσ_k, with
/// δσ_k = c_q·δq₁ + c_v·δq̇₁ + c_a·δq̈₁ (sparse rows: index, value), which the scheme turns into
/// c_k·δq₁. The integrator solves with J + (1 − α_f) Σ s_k c_kᵀ (Woodbury).
struct CouplingBorder {
  struct Term {
    Vector s;
    std::vector<std::pair<Index, double>> c_q, c_v, c_a;
  };
  std::vector<Term> terms;  ///< kept between steps as buffers; `count` are in use
  std::size_t count = 0;
  /// The next term, emptied (its s keeps its storage).
  Term& add() {
    if (count == terms.size()) terms.emplace_back();
    Term& t = terms[count++];
    t.c_q.clear();
    t.c_v.clear();
    t.c_a.clear();
    return t;
  }
  void clear() { count = 0; }
};
/// States a system integrates beside q by its own rule, coupled to each step (a free spool's spin
/// ψ, Ω): the values the system reads at a trial time t₁ (its scales c, k and its forces) follow
/// the trial state this object holds, which the integrator keeps in step with q.
class CoupledState {
 public:
  virtual ~CoupledState() = default;
  /// A new trial step from the accepted state at t₀ to t₁: predicts the trial state at t₁.
  virtual void predict(double t0, double t1) = 0;
  /// Re-evaluates the trial state at t₁ from the trial (q₁, q̇₁, q̈₁) and the nonlinear force g₁
  /// evaluated there (with its tangent, if given), which it may change (a free spool takes the
  /// rigid-body share of the torques). Fills `border` (if given) for the Newton step. Returns how
  /// much the values the system reads moved, relative to their size.
  virtual double update(double t0, double t1, const Vector& q1, const Vector& v1, const Vector& a1,
                        Vector& g1, const NonlinearTangent* tangent, CouplingBorder* border) = 0;
  /// The same at an accepted state (the start, a restart after a breakpoint): evaluates its
  /// rates there and may change g; `a` is the last known acceleration (zero at the start).
  virtual void settle(double t, const Vector& q, const Vector& v, const Vector& a, Vector& g) = 0;
  /// The trial state at t₁ becomes the accepted one.
  virtual void accept(double t1) = 0;
};

class SecondOrderSystem {
 public:
  virtual ~SecondOrderSystem() = default;

  virtual Index size() const = 0;
  virtual const SparseMatrix& mass() const = 0;
  virtual const SparseMatrix& damping() const = 0;            ///< C₀
  virtual const SparseMatrix& varying_damping() const = 0;    ///< C₁
  virtual const SparseMatrix& stiffness() const = 0;          ///< K₀
  virtual const SparseMatrix& varying_stiffness() const = 0;  ///< K₁
  virtual double damping_scale(double t) const = 0;           ///< c(t)
  virtual double stiffness_scale(double t) const = 0;         ///< k(t)

  /// f(t) (sets `force`, which has size()).
  virtual void external_force(double t, Vector& force) const = 0;
  /// Adds g(q, q̇, t) to `force` and, if `tangent` is given, appends ∂g/∂q and ∂g/∂q̇.
  /// Returns false if g is identically zero at this state (no element active).
  virtual bool add_nonlinear_force(double t, const Vector& q, const Vector& qdot, Vector& force,
                                   NonlinearTangent* tangent) const = 0;
  /// True if g can ever be non-zero.
  virtual bool nonlinear() const = 0;
  /// DOF pairs whose tangent entries g may produce (to fix the sparsity pattern once).
  virtual std::vector<std::pair<Index, Index>> nonlinear_pattern() const = 0;
  /// Times where f or the coefficients jump (speed-profile corners, sudden loads).
  virtual std::vector<double> breakpoints() const = 0;
  /// The state integrated beside q, if any. It is changed by the integration: a system that has
  /// one serves one integration at a time.
  virtual CoupledState* coupled_state() const { return nullptr; }
};

}  // namespace rubdyn
