// Nonlinear force elements (contact, rub, nonlinear springs): given the state they return their
// force on the rotor and its analytic tangent, and nothing else. They know nothing of the
// integrator (interaction sits below analysis in the layers); the integrator assembles them.
#pragma once

#include <string>
#include <string_view>
#include <vector>

#include "rubdyn/core/types.hpp"

namespace rubdyn {

class RubStrip;

/// Everything besides q and q̇ that a force element may depend on at one instant.
struct KinematicState {
  double time = 0;          ///< t (s)
  double angle = 0;         ///< ψ (rad)
  double speed = 0;         ///< Ω (rad/s)
  double acceleration = 0;  ///< Ω̇ (rad/s²)
};

/// A force element's output on its own DOFs (the order of dofs()).
struct ForceContribution {
  Vector force;           ///< f (force / moment units)
  Matrix d_force_d_q;     ///< ∂f/∂q
  Matrix d_force_d_qdot;  ///< ∂f/∂q̇
  /// Power dissipated by friction or plowing at the contact: force × slip velocity (≥ 0 while
  /// the contact slips in the direction the law assumes; the spin drive supplies the part due to
  /// Ω R), plus the normal law's beyond its elastic part (contact damping, and the elastic energy
  /// a floored law lets go: contact_law.hpp). An elastic normal law dissipates nothing.
  double dissipated_power = 0;
  bool active = false;         ///< false when the element exerts no force (e.g. an open gap)
  int contacts = 0;            ///< blades or gap elements in contact
  double max_penetration = 0;  ///< largest penetration among the contacts (length unit)
  /// Set by an element on many DOFs that loads few of them at a time (a contact on a casing
  /// ring touches two of its nodes): the local DOFs (positions in dofs(), each once) that this
  /// evaluation's force and tangents use. Every entry outside them is zero, so an assembly
  /// need only read these rows and columns. Empty: any entry may be non-zero.
  std::vector<Index> touched;
};

class ForceElement {
 public:
  virtual ~ForceElement() = default;
  virtual std::string_view kind() const = 0;
  /// How many contacts the element can have at once (blades, gap elements; 1 for a radial gap,
  /// 0 for an element without contact): the denominator of a share of contacts.
  virtual int contact_points() const = 0;
  /// True if the element turns with the rotor and does not change in time: rotating the state
  /// and the spin angle together by any angle about the axis rotates the force the same way.
  /// Only then is a synchronous whirl an equilibrium in the rotor frame (rub_stability.hpp).
  virtual bool axisymmetric() const { return false; }
  /// The clearance boundary the rotor node meets, in the x–y plane (length): a closed polyline,
  /// first point repeated last, for pictures of the orbit. Empty if the element has none.
  virtual std::vector<Eigen::Vector2d> clearance_outline() const { return {}; }
  /// Times (s) where the element's law changes abruptly, for the integrator to land on.
  virtual std::vector<double> breakpoints() const { return {}; }
  const std::string& name() const { return name_; }
  /// Global DOF indices the element reads and loads.
  const std::vector<Index>& dofs() const { return dofs_; }
  /// DOFs of the element's own that no model node holds (flexible blades' tip deflections),
  /// integrated with the model's in a transient run: the local vectors hold them after dofs().
  /// Linear analyses do not see them. 0: none.
  virtual Index own_dof_count() const { return 0; }
  /// The mass the own DOFs bring (local indices, positions in dofs() then the own DOFs, both
  /// ways for an off-diagonal entry): constant, added to the system's mass matrix.
  virtual std::vector<Eigen::Triplet<double>> own_mass() const { return {}; }
  /// What a run of time step h (s) starting at `start` should be warned of for this element
  /// (a step too coarse for its wear, an own DOF far beyond the step under a scheme without
  /// numerical damping, `undamped_scheme`): sentences, none if fine.
  virtual std::vector<std::string> step_warnings(const KinematicState& start, double h,
                                                 bool undamped_scheme) const {
    (void)start, (void)h, (void)undamped_scheme;
    return {};
  }
  /// What a run records of the own DOFs `own` (own_dof_count() values) at a state: for
  /// flexible blades, each tip's deflection along its motion in the rotating frame (length).
  virtual Vector own_dof_report(const KinematicState& state, const Vector& own) const {
    (void)state;
    return own;
  }
  /// dofs().size() + own_dof_count(): the size of the local q, q̇ and force.
  Index local_size() const { return static_cast<Index>(dofs_.size()) + own_dof_count(); }

  /// The size of the element's own state (a rub strip's worn depths, rub_strip.hpp), kept by
  /// the integration beside q: each trial step advances it from the last accepted state with
  /// advance_state(), an accepted step keeps it and a rejected one drops it. 0: none.
  virtual Index state_size() const { return 0; }
  /// A rub strip the element wears, whose depths are the state's first entries (null: none).
  virtual const RubStrip* rub_strip() const { return nullptr; }
  /// The state at the start of a run (size state_size()).
  virtual Vector initial_state() const { return Vector(); }
  /// The state at the end of a step of h (s) from `accepted`, the step ending at the kinematic
  /// state and the local (q, q̇) given: the element's own rule. The force over the step reads
  /// `accepted` (the rule is explicit in the state).
  virtual void advance_state(const KinematicState& state, const Vector& q, const Vector& qdot,
                             double h, const Vector& accepted, Vector& next) const;

  /// Evaluates the element at local displacements q and velocities qdot (on dofs(), then the
  /// own DOFs: local_size()).
  /// Checks the sizes (always, also in release builds: ModelError naming the element),
  /// then calls do_evaluate(); `out` is resized and zeroed first (only its touched entries, if
  /// it lists them and has the sizes already: it is then zero elsewhere).
  void evaluate(const KinematicState& state, const Vector& q, const Vector& qdot,
                ForceContribution& out) const;
  /// The same in the element's own state `element_state` (size state_size(); evaluate()
  /// without it takes initial_state()). ModelError for a state of the wrong size.
  void evaluate(const KinematicState& state, const Vector& q, const Vector& qdot,
                const Vector& element_state, ForceContribution& out) const;

 protected:
  ForceElement(std::string name, std::vector<Index> dofs)
      : name_(std::move(name)), dofs_(std::move(dofs)) {}
  virtual void do_evaluate(const KinematicState& state, const Vector& q, const Vector& qdot,
                           ForceContribution& out) const = 0;
  /// An element with a state evaluates in it here (the default ignores it).
  virtual void do_evaluate_in_state(const KinematicState& state, const Vector& q,
                                    const Vector& qdot, const Vector& element_state,
                                    ForceContribution& out) const {
    (void)element_state;
    do_evaluate(state, q, qdot, out);
  }

 private:
  [[noreturn, gnu::cold, gnu::noinline]] void throw_wrong_size(Index q, Index qdot) const;
  void prepare(const Vector& q, const Vector& qdot, ForceContribution& out) const;
  std::string name_;
  std::vector<Index> dofs_;
};

/// A circle of `radius` about `centre` as a closed polyline of 361 points (clearance_outline()).
std::vector<Eigen::Vector2d> circle_outline(double radius, const Eigen::Vector2d& centre);

}  // namespace rubdyn
