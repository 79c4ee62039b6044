// A free spool: its spin ψ and speed Ω integrated with the structure from the torques on it
// (docs/theory.md §2.10), as the CoupledState of a RotorTransientSystem. The spin is the rotor's
// rigid-body rotation about its axis: J Ω̇ = T, with J the polar inertia of the spool's torsional
// DOFs and T the sum of the interaction elements' torques, the unbalance's reaction, the drag and
// the given torques. The elastic twist keeps the rest: the spool takes the rigid-body share of
// every torque (w_i T, w_i = (M 1)_i / J), so the twist has no rigid-body motion of its own.
//
// Ω and ψ follow the trapezoidal rule, Ω₁ = Ω₀ + h/2 (Ω̇₀ + Ω̇₁), ψ₁ = ψ₀ + h/2 (Ω₀ + Ω₁),
// iterated with each Newton iteration of the step, so that the step converges on a consistent
// (q, Ω). Each torque's work is summed as h/2 (T₀ + T₁) (Ω₀ + Ω₁)/2, which makes the spin's
// kinetic energy change equal their sum to round-off.
#pragma once

#include <vector>

#include "rubdyn/analysis/linear_system.hpp"
#include "rubdyn/interaction/force_element.hpp"
#include "rubdyn/model/loads.hpp"
#include "rubdyn/model/rotor_model.hpp"
#include "rubdyn/model/spool_torques.hpp"
#include "rubdyn/solvers/second_order_system.hpp"

namespace rubdyn {

/// The torques about +z on the spool (force·length), or their work (force·length).
struct SpoolTorqueTerms {
  double interactions = 0;  ///< the interaction elements' torques (friction, plowing)
  double unbalance = 0;     ///< the reaction of the unbalance masses: −U e_t · ü at each
  double drag = 0;          ///< −(a + b Ω + c Ω²)
  double versus_speed = 0;  ///< T(Ω)
  double versus_time = 0;   ///< T(t)
  double total() const { return interactions + unbalance + drag + versus_speed + versus_time; }
};

struct SpoolState {
  double time = 0;          ///< s
  double angle = 0;         ///< ψ (rad)
  double speed = 0;         ///< Ω (rad/s)
  double acceleration = 0;  ///< Ω̇ (rad/s²)
  SpoolTorqueTerms torque;  ///< at this time
  SpoolTorqueTerms work;    ///< of each torque since t = 0
};

class FreeSpool final : public CoupledState {
 public:
  /// `spool` are the spool's torsional DOFs (model DOF indices), `local` their positions in the
  /// integrated state (−1 where not integrated); likewise for the unbalanced nodes' ux and uy.
  FreeSpool(const LinearRotorSystem& linear, std::vector<Index> spool, std::vector<Index> local,
            std::vector<Unbalance> unbalances, std::vector<std::pair<Index, Index>> unbalance_local,
            FreeSpin spin);

  /// J (mass·length²): 1ᵀ M 1 over the spool's torsional DOFs.
  double polar_inertia() const { return polar_inertia_; }
  /// The spool's torsional DOFs (model DOF indices).
  const std::vector<Index>& dofs() const { return dofs_; }
  const FreeSpin& spin() const { return spin_; }
  /// The accepted state (at the last accepted step).
  const SpoolState& accepted() const { return accepted_; }
  /// ψ, Ω, Ω̇ at t: the trial state for a time past the accepted one, else the accepted state.
  KinematicState kinematics(double t) const;
  /// Back to t = 0 at Ω(0), before a run.
  void reset();
  /// Goes on from another spool's accepted state (the same rotor after a change of its
  /// inertia): ψ, Ω and the works are kept, Ω̇ follows at the next settle.
  void continue_from(const SpoolState& state);
  /// Takes the rigid-body share of the interaction torques out of the nonlinear forces g (on the
  /// integrated DOFs) and returns their sum, the torque on the spin (0 with `interactions`
  /// off, when g is left alone).
  double remove_rigid_share(Vector& g) const;
  /// Ω̇ at the accepted time as the step that ended there had it, before a restart at a
  /// breakpoint re-evaluated it (rad/s²).
  double acceleration_before_settle() const { return acceleration_before_settle_; }

  void predict(double t0, double t1) override;
  double update(double t0, double t1, const Vector& q1, const Vector& v1, const Vector& a1,
                Vector& g1, const NonlinearTangent* tangent, CouplingBorder* border) override;
  /// For the Newton border (update()): the gyroscopic matrix G and Kst over the integrated
  /// DOFs. Without them the spin still follows each iteration, only more slowly.
  void set_coupling_matrices(SparseMatrix gyroscopic, SparseMatrix spin_acceleration);
  void settle(double t, const Vector& q, const Vector& v, const Vector& a, Vector& g) override;
  void accept(double t1) override;

 private:
  // At an accepted state (`at_state`) an unbalance is present from its onset on; in a trial step
  // ending on the onset it is not yet (the left limit).
  double unbalance_torque(double t, double angle, const Vector& a, bool at_state) const;
  // The residual's sensitivity to Ω̇₁ and Ω̇₁'s to the step (see update()).
  void fill_border(double h, const Vector& q1, const Vector& v1, double drive_slope,
                   const NonlinearTangent* tangent, CouplingBorder& border) const;
  // Sets the torques of `s` at its speed and time from the interaction and unbalance torques.
  void set_torques(SpoolState& s, double interactions, double unbalance) const;

  std::vector<Index> dofs_, local_;
  std::vector<double> share_;   // w_i = (M 1)_i / J, per spool DOF
  std::vector<bool> on_spool_;  // per integrated DOF: one of the spool's
  std::vector<Unbalance> unbalances_;
  std::vector<std::pair<Index, Index>> unbalance_local_;
  FreeSpin spin_;
  double polar_inertia_ = 0;
  SparseMatrix gyroscopic_, spin_acceleration_;  // over the integrated DOFs, for the border
  // fill_border's buffers: the spool rows' sums of the tangent (column, value).
  mutable std::vector<std::pair<Index, double>> torque_q_, torque_v_;
  SpoolState accepted_, trial_;
  bool trial_active_ = false;
  double acceleration_before_settle_ = 0;
};

/// The torsional DOFs of the spool that holds node `node` (a node position): the rz DOFs of its
/// independent block. Throws ModelError naming the node if the block has no polar inertia, or if
/// it is held in torsion (K or C do not leave a rigid rotation free: a torsional spring or damper
/// to ground), which a free spin cannot have. `model` (if given) names nodes and DOFs by id.
std::vector<Index> spool_torsion_dofs(const LinearRotorSystem& linear, Index node,
                                      const RotorModel* model = nullptr);

}  // namespace rubdyn
