#include "rubdyn/interaction/radial_gap.hpp"

#include <algorithm>
#include <cmath>
#include <numbers>

#include <fmt/format.h>

#include "rubdyn/core/error.hpp"

namespace rubdyn {
namespace {

double max_value(const PiecewiseLinear& f) {  // the largest value: it is linear between points
  double m = f.values().front();
  for (double v : f.values()) m = std::max(m, v);
  return m;
}

std::vector<Index> gap_dofs(Index rotor, std::optional<Index> casing, bool torque) {
  std::vector<Index> d = {global_dof(rotor, Dof::Ux), global_dof(rotor, Dof::Uy)};
  if (torque) d.push_back(global_dof(rotor, Dof::Rz));
  if (casing) {
    d.push_back(global_dof(*casing, Dof::Ux));
    d.push_back(global_dof(*casing, Dof::Uy));
  }
  return d;
}

}  // namespace

void check_radial_gap(const RadialGapParameters& p, std::string_view element) {
  const auto fail = [&](std::string_view what) {
    throw ModelError(fmt::format("{}: {}", element, what));
  };
  if (!(p.clearance >= 0)) fail("clearance must be >= 0");
  if (!(p.friction.min_value() >= 0)) fail("friction must be >= 0");
  if (!(p.radius >= 0)) fail("the radius must be >= 0");
  if (!p.casing_offset.allFinite()) fail("the casing offset must be finite");
  ContactLaw{p.stiffness, p.exponent, p.force_table, p.contact_damping}.check(element);
  if (!(p.clearance + p.profile.min_change() >= 0))
    fail("the casing profile closes the clearance somewhere (g + Δ < 0)");
  if (p.slip == RadialGapParameters::Slip::Surface && !(p.regularization_velocity > 0))
    fail("slip = surface needs a regularization velocity > 0");
  if (p.static_friction != 0) {
    if (p.slip != RadialGapParameters::Slip::Surface || !(p.stribeck_velocity > 0))
      fail("static friction needs slip = surface and a Stribeck velocity > 0");
    if (!(p.friction.min_value() > 0) || !(p.static_friction >= max_value(p.friction)))
      fail("static friction needs a friction > 0 at all times and at most the static one");
  }
}

SlipFactor slip_factor(const RadialGapParameters& p, double mu, double v_slip) {
  if (p.slip != RadialGapParameters::Slip::Surface) return {};
  const double t = std::tanh(v_slip / p.regularization_velocity);
  SlipFactor f{t, (1 - t * t) / p.regularization_velocity};
  if (p.static_friction > 0) {
    // Stick–slip: μ(v) = μ + (μ_s − μ) exp(−(v/v_s)²), so σ = (1 + a e) tanh(v/v_reg) with
    // a = μ_s/μ − 1 and e = exp(−(v/v_s)²), smooth through v = 0.
    const double a = p.static_friction / mu - 1, x = v_slip / p.stribeck_velocity;
    const double e = std::exp(-x * x);
    f.value = (1 + a * e) * t;
    f.slope = (1 + a * e) * f.slope - 2 * a * e * x / p.stribeck_velocity * t;
  }
  return f;
}

RadialGap::RadialGap(std::string name, Index rotor_node, std::optional<Index> case_node,
                     RadialGapParameters parameters)
    : ForceElement(std::move(name), gap_dofs(rotor_node, case_node, parameters.radius > 0)),
      p_(std::move(parameters)),
      law_{p_.stiffness, p_.exponent, p_.force_table, p_.contact_damping},
      has_case_(case_node.has_value()),
      has_torque_(p_.radius > 0) {
  check_radial_gap(p_, "radial gap");
  RubStripParameters wear = p_.wear;
  if (wear.radius == 0) wear.radius = p_.radius;
  if (wear.law == RubStripParameters::Law::Archard && !(wear.radius > 0))
    throw ModelError("radial gap: Archard wear needs the rotor's radius at the contact (radius)");
  strip_ = RubStrip(wear, "radial gap");
}

void RadialGap::do_evaluate(const KinematicState& state, const Vector& q, const Vector& qdot,
                            ForceContribution& out) const {
  evaluate_gap(state, q, qdot, nullptr, out);
}

void RadialGap::do_evaluate_in_state(const KinematicState& state, const Vector& q,
                                     const Vector& qdot, const Vector& element_state,
                                     ForceContribution& out) const {
  evaluate_gap(state, q, qdot, strip_.wears() ? &element_state : nullptr, out);
}

std::vector<std::string> RadialGap::step_warnings(const KinematicState& start, double h,
                                                  bool) const {
  return strip_.step_warnings(fmt::format("radial gap \"{}\"'s rub strip", name()), h, law_,
                              start.speed * strip_.parameters().radius);
}

void RadialGap::advance_state(const KinematicState& state, const Vector& q, const Vector& qdot,
                              double h, const Vector& accepted, Vector& next) const {
  next = accepted;
  if (!strip_.wears()) return;
  // The contact at the step's end wears the strip at its angle θ (of u − u_case − offset); the
  // wear's work is the elastic energy of the penetration it removed.
  const Index cx = p_.radius > 0 ? 3 : 2;
  Eigen::Vector2d u(q[0], q[1]), ud(qdot[0], qdot[1]);
  if (dofs().size() > static_cast<std::size_t>(cx)) {
    u -= Eigen::Vector2d(q[cx], q[cx + 1]);
    ud -= Eigen::Vector2d(qdot[cx], qdot[cx + 1]);
  }
  u -= p_.casing_offset;
  const double r = u.norm();
  if (r == 0) return;
  const double theta = std::atan2(u.y(), u.x());
  const double raw = r - p_.clearance - (p_.profile.round() ? 0.0 : p_.profile.at(theta).change);
  if (!(raw > strip_.depth(accepted, theta))) return;  // no new wear
  const double delta = raw - strip_.force_depth(accepted, theta);
  const Eigen::Vector2d er = u / r, et(-er.y(), er.x());
  const double n = delta > 0 ? law_.at(delta, er.dot(ud)).force : 0.0;
  const double twist_rate = p_.radius > 0 ? qdot[2] : 0.0;
  strip_.wear(theta, raw, n, (state.speed + twist_rate) * p_.radius + et.dot(ud), h, next);
  next[next.size() - 1] += law_.potential(raw - strip_.force_depth(accepted, theta)) -
                           law_.potential(raw - strip_.force_depth(next, theta));
}

void RadialGap::evaluate_gap(const KinematicState& state, const Vector& q, const Vector& qdot,
                             const Vector* wear, ForceContribution& out) const {
  using Vec2 = Eigen::Vector2d;
  using Mat2 = Eigen::Matrix2d;
  const Index cx = has_torque_ ? 3 : 2;  // position of the case DOFs, if any
  Vec2 u(q[0], q[1]), ud(qdot[0], qdot[1]);
  if (has_case_) {
    u -= Vec2(q[cx], q[cx + 1]);
    ud -= Vec2(qdot[cx], qdot[cx + 1]);
  }
  u -= p_.casing_offset;  // a constant shift: the tangents below are those of u
  const double r = u.norm();
  if (r == 0) return;
  const Vec2 er = u / r, et(-er.y(), er.x());  // e_t: the direction of spin at the contact
  // An out-of-round casing: δ = r − g − Δ(θ), θ the angle of u, so ∂δ/∂u = e_r − (Δ′/r) e_t =: ν
  // (the casing's normal there, not of unit length). A round one has ν = e_r.
  CasingProfile::Value shape;
  if (!p_.profile.round() || wear) {
    const double theta = std::atan2(u.y(), u.x());
    if (!p_.profile.round()) shape = p_.profile.at(theta);
    if (wear) {  // the worn strip adds to the casing's change like a profile
      shape.change += strip_.force_depth(*wear, theta);
      shape.slope += strip_.force_depth_slope(*wear, theta);
    }
  }
  const double delta = r - p_.clearance - shape.change;
  if (!(delta > 0)) return;

  const Mat2 J = (Mat2() << 0, -1, 1, 0).finished();
  const Mat2 der = (Mat2::Identity() - er * er.transpose()) / r;  // ∂e_r/∂u
  const Mat2 det = J * der;                                       // ∂e_t/∂u
  const double lean = shape.slope / r;                            // Δ′/r
  const Vec2 nu = lean == 0 ? er : Vec2(er - lean * et);
  // ∂ν/∂u = ∂e_r/∂u − e_t ∂(Δ′/r)/∂uᵀ − (Δ′/r) ∂e_t/∂u, with ∂(Δ′/r)/∂u = −(Δ′/r²) e_r
  // (Δ″ = 0 between the profile's points).
  const Mat2 dnu = lean == 0 ? der : Mat2(der + (lean / r) * et * er.transpose() - lean * det);
  // N(δ, δ̇) with δ̇ = ν·u̇, and its gradients: ∂δ̇/∂u = (∂ν/∂u)ᵀ u̇, ∂δ̇/∂u̇ = ν.
  const ContactLaw::Value law = law_.at(delta, nu.dot(ud));
  const double n = law.force;
  if (!(n > 0)) {  // separating faster than the contact follows: no force
    out.dissipated_power = law.dissipated_power;
    return;
  }
  const Vec2 dn_du = law.d_penetration * nu + law.d_rate * (dnu.transpose() * ud);
  const Vec2 dn_dv = law.d_rate * nu;
  // Friction "against spin" needs spin: at rest (Ω = 0, e.g. a static start) there is none.
  const double mu = p_.slip == RadialGapParameters::Slip::Spin && !(state.speed > 0)
                        ? 0.0
                        : p_.friction(state.time);

  // Normal part: F = −N ν (−N e_r for a round casing), the gradient of the contact's potential.
  Vec2 f = -n * nu;
  Mat2 dfdu = -nu * dn_du.transpose() - n * dnu;
  Mat2 dfdv = -nu * dn_dv.transpose();
  Vec2 dtorque_du = Vec2::Zero(), dtorque_dv = Vec2::Zero(), df_dtwist = Vec2::Zero();
  double torque = 0, dtorque_dtwist = 0;

  double s = 1, v_slip = 0;
  if (mu != 0) {
    // Slip velocity of the rotor surface over the casing at the contact point:
    // v = (Ω + ṙz) R + e_t·u̇ (the whirl part e_t·u̇ = (u × u̇)_z / r).
    const double twist_rate = has_torque_ ? qdot[2] : 0.0;
    v_slip = (state.speed + twist_rate) * p_.radius + et.dot(ud);
    // Friction −μ N s e_t, s = 1 (against spin) or tanh(v/v_reg) (against the surface slip).
    Vec2 ds_du = Vec2::Zero(), ds_dv = Vec2::Zero();
    double ds_dtwist = 0;
    if (p_.slip == RadialGapParameters::Slip::Surface) {
      const SlipFactor slip = slip_factor(p_, mu, v_slip);
      s = slip.value;
      const double sp = slip.slope;
      const double w = u.x() * ud.y() - u.y() * ud.x();
      ds_du = sp * (Vec2(ud.y(), -ud.x()) / r - (w / (r * r)) * er);  // ∂(e_t·u̇)/∂u
      ds_dv = sp * et;
      ds_dtwist = sp * p_.radius;
    }
    f += -mu * n * s * et;
    dfdu += -mu * (s * et * dn_du.transpose() + n * et * ds_du.transpose() + n * s * det);
    dfdv += -mu * et * (s * dn_dv + n * ds_dv).transpose();
    if (has_torque_) {
      df_dtwist = -mu * n * et * ds_dtwist;
      // The tangential force at radius R brakes the spin: M_z = −μ N s R.
      torque = -mu * n * s * p_.radius;
      dtorque_du = -mu * p_.radius * (s * dn_du + n * ds_du);
      dtorque_dv = -mu * p_.radius * (s * dn_dv + n * ds_dv);
      dtorque_dtwist = -mu * p_.radius * n * ds_dtwist;
    }
    out.dissipated_power = mu * n * s * v_slip;
  }
  out.dissipated_power += law.dissipated_power;

  out.active = true;
  out.contacts = 1;
  out.max_penetration = delta;
  out.force.segment<2>(0) = f;
  out.d_force_d_q.block<2, 2>(0, 0) = dfdu;
  out.d_force_d_qdot.block<2, 2>(0, 0) = dfdv;
  if (has_torque_) {
    out.force[2] = torque;
    out.d_force_d_q.block<1, 2>(2, 0) = dtorque_du.transpose();
    out.d_force_d_qdot.block<1, 2>(2, 0) = dtorque_dv.transpose();
    out.d_force_d_qdot.block<2, 1>(0, 2) = df_dtwist;
    out.d_force_d_qdot(2, 2) = dtorque_dtwist;
  }
  if (has_case_) {
    // The casing takes the opposite force; u = u_rotor − u_case.
    out.force.segment<2>(cx) = -f;
    out.d_force_d_q.block<2, 2>(0, cx) = -dfdu;
    out.d_force_d_q.block<2, 2>(cx, 0) = -dfdu;
    out.d_force_d_q.block<2, 2>(cx, cx) = dfdu;
    out.d_force_d_qdot.block<2, 2>(0, cx) = -dfdv;
    out.d_force_d_qdot.block<2, 2>(cx, 0) = -dfdv;
    out.d_force_d_qdot.block<2, 2>(cx, cx) = dfdv;
    if (has_torque_) {
      out.d_force_d_q.block<1, 2>(2, cx) = -dtorque_du.transpose();
      out.d_force_d_qdot.block<1, 2>(2, cx) = -dtorque_dv.transpose();
      out.d_force_d_qdot.block<2, 1>(cx, 2) = -df_dtwist;
    }
  }
}

std::vector<Eigen::Vector2d> RadialGap::clearance_outline() const {
  if (p_.profile.round()) return circle_outline(p_.clearance, p_.casing_offset);
  std::vector<Eigen::Vector2d> points;  // a point a degree, the first repeated last
  for (int k = 0; k <= 360; ++k) {
    const double a = k * std::numbers::pi / 180;
    const double radius = p_.clearance + p_.profile.at(a).change;
    points.push_back(p_.casing_offset + radius * Eigen::Vector2d(std::cos(a), std::sin(a)));
  }
  return points;
}

}  // namespace rubdyn
