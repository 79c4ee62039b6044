// Nonlinear radial gap (NASTRAN NLRGAP-like, theory.md §6.2): a circular clearance between a rotor
// node and the casing (ground, or a case node). Penetration δ = r − g; normal force N = k δ (or a
// force–penetration table); friction μ N against spin (default) or against the true slip
// velocity of the contact point with a regularised Coulomb law.
#pragma once

#include <optional>
#include <string_view>

#include "rubdyn/core/piecewise_linear.hpp"
#include "rubdyn/interaction/casing_profile.hpp"
#include "rubdyn/interaction/contact_law.hpp"
#include "rubdyn/interaction/force_element.hpp"
#include "rubdyn/interaction/rub_strip.hpp"

namespace rubdyn {

struct RadialGapParameters {
  double clearance = 0;  ///< g (length)
  /// N(δ, δ̇) = k δᵉ, or a table of force (force unit) vs penetration (length) starting at 0,
  /// plus c δ̇, floored at 0 (contact_law.hpp).
  double stiffness = 0;  ///< k (force/lengthᵉ), used when `force_table` is empty
  double exponent = 1;   ///< e ≥ 1 (1: linear)
  std::optional<PiecewiseLinear> force_table;
  double contact_damping = 0;     ///< c (force·s/length), on the radial rate δ̇ = e_r·u̇
  PiecewiseLinear friction{0.0};  ///< μ, constant or vs time (s)
  enum class Slip { Spin, Surface };
  /// Spin: friction always opposes the rotation (NASTRAN, the paper). Surface: it opposes the
  /// slip velocity v = Ω R + (u × u̇)_z / r, regularised as μ N tanh(v / v_reg).
  Slip slip = Slip::Spin;
  double radius = 0;                   ///< R: rotor radius at the contact (length); 0 = none
  double regularization_velocity = 0;  ///< v_reg (length/s), Surface only
  /// Stick–slip (Surface only; 0: none): μ_s ≥ μ, the friction at rest, falling to μ over the
  /// slip speed v_s as μ(v) = μ + (μ_s − μ) exp(−(v/v_s)²) (a Stribeck curve), so the force is
  /// μ(v) N tanh(v/v_reg).
  double static_friction = 0;    ///< μ_s
  double stribeck_velocity = 0;  ///< v_s (length/s)
  /// The casing centre relative to the rotor axis (or to the case node) at rest (length): the
  /// gap closes where |u − u_case − offset| = clearance.
  Eigen::Vector2d casing_offset = Eigen::Vector2d::Zero();
  /// An out-of-round casing: the clearance is g + Δ(θ) at the angle θ of the contact (of
  /// u − u_case − offset); round when empty (casing_profile.hpp).
  CasingProfile profile;
  /// An abradable rub strip the rotor wears at the contact's angle (rub_strip.hpp), the rigid
  /// casing's only; its radius defaults to `radius`.
  RubStripParameters wear;
};

/// The friction's direction factor σ and dσ/dv at the slip speed v (length/s), for friction
/// −μ N σ e_t: 1 against spin; against the surface slip tanh(v/v_reg), times the Stribeck rise
/// (1 + (μ_s/μ − 1) exp(−(v/v_s)²)) with stick–slip (μ > 0 then).
struct SlipFactor {
  double value = 1, slope = 0;
};
SlipFactor slip_factor(const RadialGapParameters& p, double mu, double v_slip);
/// ModelError unless the parameters are consistent (the clearance, friction, contact law,
/// slip and stick–slip rules), naming `element`.
void check_radial_gap(const RadialGapParameters& p, std::string_view element);

class RadialGap final : public ForceElement {
 public:
  /// `rotor_node` and optional `case_node` are node positions in the model. With a radius R > 0
  /// the friction torque −μ N R loads the rotor's torsion DOF rz.
  RadialGap(std::string name, Index rotor_node, std::optional<Index> case_node,
            RadialGapParameters parameters);
  std::string_view kind() const override { return "radial_gap"; }
  int contact_points() const override { return 1; }
  bool axisymmetric() const override { return p_.friction.is_constant() && !strip_.wears(); }
  std::vector<Eigen::Vector2d> clearance_outline() const override;
  const RadialGapParameters& parameters() const { return p_; }
  /// The rub strip's worn depths and the wear's work, when it wears.
  Index state_size() const override { return strip_.state_size(); }
  Vector initial_state() const override { return strip_.initial_state(); }
  void advance_state(const KinematicState& state, const Vector& q, const Vector& qdot, double h,
                     const Vector& accepted, Vector& next) const override;
  const RubStrip* rub_strip() const override { return strip_.wears() ? &strip_ : nullptr; }
  /// A rub strip's Archard step too coarse (the linear law's k, the rotor's surface speed Ω R).
  std::vector<std::string> step_warnings(const KinematicState& start, double h,
                                         bool undamped_scheme) const override;

 private:
  void do_evaluate(const KinematicState& state, const Vector& q, const Vector& qdot,
                   ForceContribution& out) const override;
  void do_evaluate_in_state(const KinematicState& state, const Vector& q, const Vector& qdot,
                            const Vector& element_state, ForceContribution& out) const override;
  void evaluate_gap(const KinematicState& state, const Vector& q, const Vector& qdot,
                    const Vector* wear, ForceContribution& out) const;
  RadialGapParameters p_;
  RubStrip strip_;
  ContactLaw law_;
  bool has_case_;
  bool has_torque_;
};

}  // namespace rubdyn
