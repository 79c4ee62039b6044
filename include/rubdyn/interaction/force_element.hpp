// Nonlinear force elements (contact, rub, nonlinear springs): given the state they return their
// force on the rotor and its analytic tangent, and nothing else. They know nothing of the
// integrator (interaction sits below analysis in the layers); the integrator assembles them.
#pragma once

#include <string>
#include <string_view>
#include <vector>

#include "rubdyn/core/types.hpp"

namespace rubdyn {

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

  /// Evaluates the element at local displacements q and velocities qdot (on dofs()).
  /// Checks the sizes (always, also in release builds: ModelError naming the element),
  /// then calls do_evaluate(); `out` is resized and zeroed first (only its touched entries, if
  /// it lists them and has the sizes already: it is then zero elsewhere).
  void evaluate(const KinematicState& state, const Vector& q, const Vector& qdot,
                ForceContribution& out) const;

 protected:
  ForceElement(std::string name, std::vector<Index> dofs)
      : name_(std::move(name)), dofs_(std::move(dofs)) {}
  virtual void do_evaluate(const KinematicState& state, const Vector& q, const Vector& qdot,
                           ForceContribution& out) const = 0;

 private:
  [[noreturn, gnu::cold, gnu::noinline]] void throw_wrong_size(Index q, Index qdot) const;
  std::string name_;
  std::vector<Index> dofs_;
};

/// A circle of `radius` about `centre` as a closed polyline of 361 points (clearance_outline()).
std::vector<Eigen::Vector2d> circle_outline(double radius, const Eigen::Vector2d& centre);

}  // namespace rubdyn
