// The rotor as a SecondOrderSystem for the time integrators: M q̈ + (C + Ω G) q̇ + (K + Ω̇ Kst) q
// = f(t) + f_nl, with Ω(t) from a speed profile or, for a free spin, from the torques on the
// spool (analysis/free_spool.hpp), unbalance and constant loads, and nonlinear force elements
// (docs/theory.md §2).
//
// Only the active DOFs are integrated: the independent blocks of the linear system that a load,
// a force element or the initial state reaches (blocks coupled by a force element merge). The
// others stay exactly at rest — for a rotor under unbalance the axial and torsional DOFs — so
// leaving them out is exact and saves work. State vectors here are on the active DOFs; expand()
// gives the full DOF vector.
#pragma once

#include <memory>
#include <optional>
#include <vector>

#include "rubdyn/analysis/free_spool.hpp"
#include "rubdyn/analysis/linear_system.hpp"
#include "rubdyn/interaction/force_element.hpp"
#include "rubdyn/model/loads.hpp"
#include "rubdyn/model/speed_profile.hpp"
#include "rubdyn/solvers/second_order_system.hpp"

namespace rubdyn {

class RotorTransientSystem final : public SecondOrderSystem {
 public:
  /// `moving` lists further global DOFs that must be integrated (e.g. a given initial state).
  /// With `free_spin` the speed follows from the torques (`speed` is then ignored): the spool is
  /// the torsion of the first unbalanced node, else of the first force element's node, else of
  /// node 0. The system shares `linear` (never null), so it stays valid however long it lives.
  /// `speed` (or the free spin) is the reference spool's; every other spool turns at its speed
  /// ratio of it, or, if `held`, at a constant speed of its own (model/spool.hpp). A free spin
  /// needs its spool to be the reference and every other spool held.
  /// Throws ModelError if a force element, load or moving DOF lies outside the linear system,
  /// if a free spin's spool is held in torsion or has no polar inertia, or if a load or a
  /// spool breaks the spool rules of theory.md §2.12.
  RotorTransientSystem(std::shared_ptr<const LinearRotorSystem> linear, SpeedProfile speed,
                       LoadSet loads, std::vector<std::shared_ptr<const ForceElement>> forces,
                       const std::vector<Index>& moving = {},
                       std::optional<FreeSpin> free_spin = std::nullopt,
                       std::vector<HeldSpool> held = {});
  /// The same with a copy of `linear` (a temporary is safe).
  RotorTransientSystem(const LinearRotorSystem& linear, SpeedProfile speed, LoadSet loads,
                       std::vector<std::shared_ptr<const ForceElement>> forces,
                       const std::vector<Index>& moving = {},
                       std::optional<FreeSpin> free_spin = std::nullopt,
                       std::vector<HeldSpool> held = {});

  /// The active DOFs, then the force elements' own DOFs (force_element.hpp), element by element.
  Index size() const override { return static_cast<Index>(active_.size()) + own_dof_count_; }
  const SparseMatrix& mass() const override { return mass_; }
  const SparseMatrix& damping() const override { return damping_; }
  const SparseMatrix& varying_damping() const override { return gyroscopic_; }
  const SparseMatrix& stiffness() const override { return stiffness_; }
  const SparseMatrix& varying_stiffness() const override { return spin_acceleration_; }
  double damping_scale(double t) const override { return kinematics(t).speed; }
  double stiffness_scale(double t) const override { return kinematics(t).acceleration; }
  void external_force(double t, Vector& force) const override;
  /// f at the given time and spin state (the unbalances' onsets by k.time).
  void external_force(const KinematicState& k, Vector& force) const;
  bool add_nonlinear_force(double t, const Vector& q, const Vector& qdot, Vector& force,
                           NonlinearTangent* tangent) const override;
  bool nonlinear() const override { return !forces_.empty() || !speed_terms_.empty(); }
  std::vector<std::pair<Index, Index>> nonlinear_pattern() const override;
  std::vector<double> breakpoints() const override;
  /// The free spool and the force elements' own states (a rub strip's wear), integrated
  /// beside q; null when there are neither.
  CoupledState* coupled_state() const override;

  /// ψ, Ω and Ω̇ of the reference spool at t: from the profile, or a free spool's state (the
  /// accepted one, or the trial during a step).
  KinematicState kinematics(double t) const;
  /// ψ, Ω, Ω̇ of force element `k`'s spool (its first node's) at the reference's state `k0`:
  /// zero spin for a node that does not turn.
  KinematicState force_kinematics(std::size_t k, const KinematicState& reference) const {
    return force_motion_.at(k).at(reference);
  }
  /// True if a spool is held at a speed of its own (the linear system's G is then not this run's).
  bool holds_spools() const { return holds_spools_; }
  /// How a spool turns in this run: at a ratio of the reference, or held at its own speed.
  struct SpoolMotion {
    double ratio = 1.0;                ///< Ω_s / Ω while not held
    std::optional<double> held_speed;  ///< Ω_s (rad/s) if held
    /// ψ_s, Ω_s, Ω̇_s from the reference's state.
    KinematicState at(const KinematicState& reference) const;
  };
  /// The free spool, if the speed is free (its state changes as the system is integrated: one
  /// run at a time); null for a prescribed speed.
  FreeSpool* free_spool() const { return spool_.get(); }
  /// The full linear system (all DOFs), e.g. for a modal diagnosis.
  const LinearRotorSystem& linear() const { return *linear_; }
  /// The prescribed profile (for a free spin: the constant initial speed).
  const SpeedProfile& speed() const { return speed_; }
  const LoadSet& loads() const { return loads_; }
  /// The constant part of f (gravity and constant nodal loads), on the active DOFs.
  const Vector& constant_force() const { return constant_; }
  /// Gravity and every nodal load at time t (the tables' values then), without the unbalances.
  Vector nodal_force(double t) const;
  /// Adds the part of f that changes in time (the loads that follow a table, the unbalances) to
  /// an active-DOF force: f(t) = constant_force() + this. It writes only varying_force_dofs().
  void add_varying_force(const KinematicState& k, Vector& force) const;
  /// The active DOFs where f changes in time (ascending, each once).
  std::vector<Index> varying_force_dofs() const;
  /// The position of force element `k`'s first own DOF in the state vectors (its others
  /// follow), or −1 if it has none.
  Index own_dof_position(std::size_t k) const { return own_dof_position_.at(k); }
  /// Global DOF index of each active DOF (ascending).
  const std::vector<Index>& active_dofs() const { return active_; }
  /// Active position of global DOF `dof`, or −1 if it is not integrated (it stays at rest).
  Index local_index(Index dof) const { return local_[static_cast<std::size_t>(dof)]; }
  Index full_size() const { return linear_->size(); }
  /// The full DOF vector of a state vector (zeros elsewhere; the own DOFs are not the model's).
  Vector expand(const Vector& active) const;
  /// The state vector of a full DOF vector (the own DOFs at 0).
  Vector restrict(const Vector& full) const;
  const std::vector<std::shared_ptr<const ForceElement>>& forces() const { return forces_; }
  /// A copy with one more force element, after the others (a support fuse's drop, once it has
  /// failed): every DOF of it must be integrated here. The copy shares the free spool.
  std::shared_ptr<const RotorTransientSystem> with_force(
      std::shared_ptr<const ForceElement> element) const;
  /// Force element `k`'s own state (force_element.hpp) at the last accepted step (or the
  /// start); empty for an element without one. A copy made by with_force() starts from it.
  const Vector& force_state(std::size_t k) const;
  /// True if a force element keeps a state of its own (force_element.hpp).
  bool has_force_states() const { return stepper_ != nullptr; }
  /// add_nonlinear_force() in the force elements' states as they were before the last accepted
  /// step: the forces that step met at its end (an element's state changes at the accept, so
  /// an energy budget takes the step's work with these and the next step's with the new ones).
  bool add_nonlinear_force_before_accept(double t, const Vector& q, const Vector& qdot,
                                         Vector& force) const;
  /// The force elements' states back to their initial ones (a run's start).
  void reset_force_states() const;
  /// Takes the accepted states of the force elements this system shares with `from` (the same
  /// elements, a run going on with a changed rotor). It changes the run's state, as the free
  /// spool's does: one run at a time.
  void continue_force_states(const RotorTransientSystem& from) const;
  /// Evaluates force element `k` at an active-DOF state (for monitoring, not for the solve),
  /// in its accepted state.
  void evaluate_force(std::size_t k, double t, const Vector& q, const Vector& qdot,
                      ForceContribution& out) const;

 private:
  std::vector<SpoolMotion> spool_motions(const std::vector<HeldSpool>& held) const;
  void hold_spools(const std::vector<SpoolMotion>& motions);
  // Adds the nodal loads that follow a table, at time t, to an active-DOF force.
  void add_load_histories(double t, Vector& force) const;

  std::shared_ptr<const LinearRotorSystem> linear_;
  SpeedProfile speed_;
  LoadSet loads_;
  std::vector<std::shared_ptr<const ForceElement>> forces_;
  std::vector<Index> active_;
  std::vector<Index> local_;                    // global → active position, −1 if at rest
  std::vector<std::vector<Index>> force_dofs_;  // each force element's DOFs, active positions
  Index own_dof_count_ = 0;                     // the force elements' own DOFs, after active_
  std::vector<Index> own_dof_position_;         // each element's first own DOF, or −1
  // Appends the own DOFs to the matrices (their mass to M) and checks M stays positive.
  void add_own_dofs();
  bool holds_spools_ = false;
  std::vector<SpoolMotion> unbalance_motion_;  // how each unbalance's spool turns
  std::vector<SpoolMotion> force_motion_;      // each force element's, from its first node
  // The speed tables of supports (LinearRotorSystem::SpeedDependentSupport) on moving DOFs:
  // g = −ΔK(Ω) q − ΔC(Ω) q̇ on their active DOFs, ΔK_i and ΔC_i dense per table speed.
  struct SpeedTerm {
    SupportSpeedTable table;
    std::vector<Index> dofs;  // active positions
    std::vector<Matrix> stiffness, damping;
  };
  std::vector<SpeedTerm> speed_terms_;
  void add_speed_terms(double speed, const Vector& q, const Vector& qdot, Vector& force,
                       NonlinearTangent* tangent) const;
  SparseMatrix mass_, damping_, gyroscopic_, stiffness_, spin_acceleration_;
  Vector constant_;
  std::shared_ptr<FreeSpool> spool_;  // changes during a run; shared by copies of the system
  // The force elements' states, accepted and trial (one vector per element, empty without),
  // and the coupled state that advances them (forwarding to the free spool), which reads this
  // system (a copy makes its own).
  struct ForceStates {
    std::vector<Vector> accepted, trial;
    std::vector<Vector> previous;  // accepted before the last accepted step
  };
  bool add_forces(double t, const Vector& q, const Vector& qdot, Vector& force,
                  NonlinearTangent* tangent, const std::vector<Vector>& states) const;
  class ForceStateStepper;
  std::shared_ptr<ForceStates> force_states_;
  std::shared_ptr<ForceStateStepper> stepper_;
  void make_stepper();
};

}  // namespace rubdyn
