#include "rubdyn/interaction/bladed_disk.hpp"

#include <fmt/format.h>
#include <cmath>
#include <numbers>

#include "rubdyn/core/error.hpp"

namespace rubdyn {
namespace {

// Local DOF order: the disk node's ux, uy, uz, rx, ry, rz.
constexpr int kX = 0, kY = 1, kZ = 2, kRx = 3, kRy = 4, kRz = 5;

std::vector<Index> node_dofs(Index node) {
  std::vector<Index> d;
  for (int i = 0; i < kDofsPerNode; ++i) d.push_back(node * kDofsPerNode + i);
  return d;
}

}  // namespace

BladedDisk::BladedDisk(std::string name, Index node, BladedDiskParameters parameters)
    : ForceElement(std::move(name), node_dofs(node)),
      p_(std::move(parameters)),
      law_{p_.stiffness, p_.exponent, p_.force_table, p_.contact_damping} {
  // The same rules as the study reader's, for parameters set in code.
  if (p_.blades < 1 || p_.blades > 100000)
    throw ModelError(fmt::format("bladed disk: expected 1 to 100000 blades, got {}", p_.blades));
  if (!(p_.tip_radius > 0) || !(p_.casing_radius > 0))
    throw ModelError("bladed disk: tip and casing radii must be > 0");
  if (p_.casing_radius + p_.profile.min_change() < p_.tip_radius)
    throw ModelError(fmt::format(
        "bladed disk: the casing radius ({}) is below the blade tip radius ({}): the blades would "
        "start inside the casing",
        p_.casing_radius + p_.profile.min_change(), p_.tip_radius));
  if (!(p_.casing_offset.norm() <= p_.casing_radius + p_.profile.min_change() - p_.tip_radius))
    throw ModelError(
        "bladed disk: the casing offset exceeds the clearance: the blades would start inside the "
        "casing");
  law_.check("bladed disk");
  if (!(p_.friction.min_value() >= 0)) throw ModelError("bladed disk: friction must be >= 0");
  if (p_.plowing && (!(p_.plow.coefficient >= 0) || !(p_.plow.chord > 0)))
    throw ModelError("bladed disk: plowing needs D >= 0 and a chord > 0");
  if (p_.plowing && (!p_.friction.is_constant() || p_.friction(0.0) != 0.0))
    throw ModelError(
        "bladed disk: the tangential force is friction or plowing, not both (docs/theory.md "
        "§6.5)");
  for (int j = 0; j < p_.blades; ++j) {
    const double a = p_.blade_phase + 2.0 * std::numbers::pi * j / p_.blades;
    offsets_.emplace_back(std::cos(a), std::sin(a));
  }
  sin_incidence_ = std::sin(p_.plow.incidence);
  cos_incidence_ = p_.plow.axial_force ? std::cos(p_.plow.incidence) : 0.0;
}

Eigen::Vector2d BladedDisk::blade_direction(double cos_psi, double sin_psi, int j) const {
  const Eigen::Vector2d& o = offsets_[static_cast<std::size_t>(j)];
  return {cos_psi * o.x() - sin_psi * o.y(), sin_psi * o.x() + cos_psi * o.y()};
}

std::vector<BladedDisk::BladeContact> BladedDisk::blade_contacts(const KinematicState& state,
                                                                 const Vector& q,
                                                                 const Vector& qdot) const {
  std::vector<BladeContact> out;
  const Eigen::Vector2d u(q[kX], q[kY]);
  const double cp = std::cos(state.angle), sp = std::sin(state.angle);
  for (int j = 0; j < p_.blades; ++j) {
    BladeContact c;
    c.angle = state.angle + p_.blade_phase + 2.0 * std::numbers::pi * j / p_.blades;
    const Eigen::Vector2d dir = blade_direction(cp, sp, j);
    const Eigen::Vector2d tip = u + p_.tip_radius * dir - p_.casing_offset;
    c.penetration =
        tip.norm() - p_.casing_radius - p_.profile.at(std::atan2(tip.y(), tip.x())).change;
    if (c.penetration > 0 && p_.plowing) {
      const double v = state.speed * p_.tip_radius;
      double gamma = p_.plow.incidence;
      if (p_.plow.vibratory_incidence && state.speed > 0)
        gamma -= (qdot[kRy] * dir.x() - qdot[kRx] * dir.y()) / state.speed;
      c.plowing_force = p_.plow.coefficient * v * v * gamma * p_.plow.chord * c.penetration;
    }
    out.push_back(c);
  }
  return out;
}

void BladedDisk::do_evaluate(const KinematicState& state, const Vector& q, const Vector& qdot,
                             ForceContribution& out) const {
  using Vec2 = Eigen::Vector2d;
  using Mat2 = Eigen::Matrix2d;
  const Mat2 J = (Mat2() << 0, -1, 1, 0).finished();
  const Vec2 u(q[kX], q[kY]), ud(qdot[kX], qdot[kY]);
  const double mu = state.speed > 0 ? p_.friction(state.time) : 0.0;  // against spin: needs spin
  const double rb = p_.tip_radius, w = state.speed, rc = p_.casing_radius;
  const double cp = std::cos(state.angle), sp = std::sin(state.angle);
  const double nearest = rc + p_.profile.min_change();  // no tip inside this radius touches
  for (int j = 0; j < p_.blades; ++j) {
    const Vec2 dir = blade_direction(cp, sp, j);
    const double cb = dir.x(), sb = dir.y();
    const Vec2 tip = u + rb * dir - p_.casing_offset;
    if (!(tip.squaredNorm() > nearest * nearest)) continue;  // most blades are clear: no root
    const double dist = tip.norm();
    // An out-of-round casing: r_p = |p| − R_c − Δ(θ) and ν = ∂r_p/∂u = e_r − (Δ′/|p|) e_t (the
    // radial gap's, theory.md §6.1); round: ν = e_r.
    const CasingProfile::Value shape =
        p_.profile.round() ? CasingProfile::Value{} : p_.profile.at(std::atan2(tip.y(), tip.x()));
    const double rp = dist - rc - shape.change;
    if (!(rp > 0)) continue;
    const Vec2 er = tip / dist, et = J * er;
    const Mat2 der = (Mat2::Identity() - er * er.transpose()) / dist;  // ∂e_r/∂u
    const double lean = shape.slope / dist;
    const Vec2 nu = lean == 0 ? er : Vec2(er - lean * et);
    const Mat2 dnu =
        lean == 0 ? der : Mat2(der + (lean / dist) * et * er.transpose() - lean * J * der);
    const Vec2 eb(-sb, cb);  // the blade's direction of motion
    // The tip's velocity u̇ + (Ω + ṙz) R_b e_β and its radial speed into the casing ṙ_p.
    const Vec2 tip_velocity = ud + (w + qdot[kRz]) * rb * eb;
    const ContactLaw::Value law = law_.at(rp, nu.dot(tip_velocity));
    const double n = law.force;
    if (!(n > 0)) {  // separating faster than the contact follows: no force
      out.dissipated_power += law.dissipated_power;
      continue;
    }
    ++out.contacts;
    out.active = true;
    out.max_penetration = std::max(out.max_penetration, rp);
    // ∂N/∂u, ∂N/∂u̇ and ∂N/∂ṙz (∂ṙ_p/∂u = (∂ν/∂u)ᵀ ṗ, ∂ṙ_p/∂u̇ = ν, ∂ṙ_p/∂ṙz = R_b ν·e_β).
    const Vec2 dn_du = law.d_penetration * nu + law.d_rate * (dnu.transpose() * tip_velocity);
    const Vec2 dn_dud = law.d_rate * nu;
    const double dn_dwz = law.d_rate * rb * nu.dot(eb);
    // In-plane force on the blade tip and its derivatives (∂/∂u; ∂/∂(u̇x, u̇y) and ∂/∂ṙz for
    // the contact's damping; ∂/∂(ṙx, ṙy) for plowing).
    Vec2 f = -n * nu;
    Mat2 df_du = -nu * dn_du.transpose() - n * dnu;
    Mat2 df_dud = -nu * dn_dud.transpose();
    Vec2 df_dwz = -dn_dwz * nu;
    Mat2 df_drd = Mat2::Zero();  // columns: ∂/∂ṙx, ∂/∂ṙy
    out.dissipated_power += law.dissipated_power;
    if (mu != 0) {
      f += -mu * n * et;
      df_du += -mu * (et * dn_du.transpose() + n * J * der);
      df_dud += -mu * et * dn_dud.transpose();
      df_dwz += -mu * dn_dwz * et;
      // Power of friction: μ N times the tip's slip speed along e_t.
      out.dissipated_power += mu * n * et.dot(tip_velocity);
    }
    if (p_.plowing) {
      const double v = w * rb;
      double gamma = p_.plow.incidence;
      Vec2 dgamma = Vec2::Zero();  // ∂γ_t/∂(ṙx, ṙy)
      if (p_.plow.vibratory_incidence && w > 0) {
        gamma -= (qdot[kRy] * cb - qdot[kRx] * sb) / w;
        dgamma = Vec2(sb / w, -cb / w);
      }
      const double scale = p_.plow.coefficient * v * v * p_.plow.chord;  // f = scale γ r_p
      const double fp = scale * gamma * rp;
      const Vec2 dfp_du = scale * gamma * nu;  // ∂r_p/∂u = ν
      const Vec2 dfp_drd = scale * rp * dgamma;
      const double sg = sin_incidence_, cg = cos_incidence_;
      // Circumferential part against rotation: (f_x, f_y) = f sin γ₀ (sin β, −cos β) = −f sin γ₀
      // e_β.
      f += -fp * sg * eb;
      df_du += -sg * eb * dfp_du.transpose();
      df_drd += -sg * eb * dfp_drd.transpose();
      // Axial part along +z and its moments about x and y (P12, P16, P17).
      const double fa = fp * cg;
      out.force[kZ] += fa;
      out.force[kRx] += fa * rb * sb;
      out.force[kRy] += -fa * rb * cb;
      for (int k = 0; k < 2; ++k) {
        const double dq = cg * dfp_du[k], dv = cg * dfp_drd[k];
        out.d_force_d_q(kZ, k) += dq;
        out.d_force_d_q(kRx, k) += dq * rb * sb;
        out.d_force_d_q(kRy, k) += -dq * rb * cb;
        out.d_force_d_qdot(kZ, kRx + k) += dv;
        out.d_force_d_qdot(kRx, kRx + k) += dv * rb * sb;
        out.d_force_d_qdot(kRy, kRx + k) += -dv * rb * cb;
      }
      out.dissipated_power += fp * sg * ((w + qdot[kRz]) * rb + eb.dot(ud));
    }
    // Tip forces act at R_b (cos β, sin β) from the disk centre: torque M_z = R_b (cos β f_y − sin
    // β f_x).
    out.force[kX] += f.x();
    out.force[kY] += f.y();
    out.force[kRz] += rb * (cb * f.y() - sb * f.x());
    for (int k = 0; k < 2; ++k) {
      out.d_force_d_q(kX, k) += df_du(0, k);
      out.d_force_d_q(kY, k) += df_du(1, k);
      out.d_force_d_q(kRz, k) += rb * (cb * df_du(1, k) - sb * df_du(0, k));
      out.d_force_d_qdot(kX, kRx + k) += df_drd(0, k);
      out.d_force_d_qdot(kY, kRx + k) += df_drd(1, k);
      out.d_force_d_qdot(kRz, kRx + k) += rb * (cb * df_drd(1, k) - sb * df_drd(0, k));
    }
    if (law.d_rate != 0) {
      for (int k = 0; k < 2; ++k) {
        out.d_force_d_qdot(kX, k) += df_dud(0, k);
        out.d_force_d_qdot(kY, k) += df_dud(1, k);
        out.d_force_d_qdot(kRz, k) += rb * (cb * df_dud(1, k) - sb * df_dud(0, k));
      }
      out.d_force_d_qdot(kX, kRz) += df_dwz.x();
      out.d_force_d_qdot(kY, kRz) += df_dwz.y();
      out.d_force_d_qdot(kRz, kRz) += rb * (cb * df_dwz.y() - sb * df_dwz.x());
    }
  }
}

std::vector<Eigen::Vector2d> BladedDisk::clearance_outline() const {
  // The disk centre meets the casing when a tip does: a circle of radius R_c − R_b about c, or,
  // out of round, R_c + Δ(θ) − R_b at each angle (the tip nearest the wall, approximately).
  if (p_.profile.round()) return circle_outline(p_.casing_radius - p_.tip_radius, p_.casing_offset);
  std::vector<Eigen::Vector2d> points;
  for (int k = 0; k <= 360; ++k) {
    const double a = k * std::numbers::pi / 180;
    const double radius = p_.casing_radius + p_.profile.at(a).change - p_.tip_radius;
    points.push_back(p_.casing_offset + radius * Eigen::Vector2d(std::cos(a), std::sin(a)));
  }
  return points;
}

}  // namespace rubdyn
