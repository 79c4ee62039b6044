// The energy budget of a free-spin run (docs/theory.md §2.10): the kinetic and strain energy of
// the vibration and the spin's kinetic energy against the work of every force and torque, each
// summed step by step with the rule that makes Newmark's average acceleration close the budget
// exactly, so that what is left (the residual) is round-off for that scheme, and the algorithmic
// dissipation for the dissipative ones.
#pragma once

#include <vector>

#include "rubdyn/analysis/rotor_transient_system.hpp"
#include "rubdyn/solvers/generalized_alpha.hpp"

namespace rubdyn {

/// One recorded time's budget (force·length), all but the energies summed from t = 0.
struct EnergyBudgetRow {
  double kinetic = 0;           ///< ½ q̇ᵀ M q̇ of the vibration
  double strain = 0;            ///< ½ qᵀ K q
  double spin_kinetic = 0;      ///< ½ J Ω²
  double loads = 0;             ///< work of f: unbalances, gravity, nodal loads, on q
  double interactions = 0;      ///< work of the interaction forces on q (their torques' rigid-body
                                ///< share excepted) plus their torques' work on the spin
  double unbalance_torque = 0;  ///< work of the unbalances' reaction on the spin
  double drive = 0;             ///< work of the drag and the given torques on the spin
  double damping = 0;           ///< energy the dampers took (≥ 0)
  double gyroscopic = 0;  ///< work of −Ω G q̇: −Ω q̇ᵀ G q̇ = 0 (G skew); the step sum leaves O(h²)
  double spin_acceleration = 0;  ///< work of −Ω̇ Kst q
  /// The kinetic energy released parts carried away (a released blade: its share of the
  /// vibration and spin energy at the release).
  double released = 0;
  /// (kinetic + strain + spin_kinetic + released) − its value at t = 0 − the sum of the works
  /// above, with the damping taken out.
  double residual = 0;
};

/// Follows a run of `system` (which must have a free spool) step by step.
class EnergyBudgetTracker {
 public:
  explicit EnergyBudgetTracker(const RotorTransientSystem& system);
  /// The state at the start (t = 0, after the initial state is formed).
  void start(const IntegratorState& state);
  /// An accepted step's end state.
  void step(const IntegratorState& state);
  /// The run goes on with `after` (a blade released) from `state`, the same q̇ and Ω.
  void change_system(const RotorTransientSystem& before, const RotorTransientSystem& after,
                     const IntegratorState& state);
  /// The budget at the last state given.
  EnergyBudgetRow current() const;

 private:
  struct Forces {
    Vector q, v, f, g, gyroscopic, spin_acceleration, damping;
  };
  // The forces at `state` into `out`: left-sided (as the step that ends there used them) or
  // right-sided; with `before_accept`, the force elements in their states before the accept.
  void forces_at(const IntegratorState& state, bool left, Forces& out,
                 bool before_accept = false) const;
  bool at_breakpoint(double t) const;
  // ½ q̇ᵀ M q̇ and ½ qᵀ K q at `state`.
  void set_energies(const IntegratorState& state);

  const RotorTransientSystem* system_;
  std::vector<double> breakpoints_;
  Forces last_, end_;  // right-sided at the last state; the step's end (a buffer)
  Vector dq_, product_;
  EnergyBudgetRow sums_;
  double initial_energy_ = 0;
  double kinetic_ = 0, strain_ = 0;
};

}  // namespace rubdyn
