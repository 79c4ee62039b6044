#include "rubdyn/interaction/bladed_disk.hpp"

#include <fmt/format.h>
#include <algorithm>
#include <array>
#include <cmath>
#include <numbers>

#include "rubdyn/core/error.hpp"

namespace rubdyn {
namespace {

// Local DOF order: the disk node's ux, uy, uz, rx, ry, rz.
constexpr int kX = 0, kY = 1, kZ = 2, kRx = 3, kRy = 4, kRz = 5;

// The disk node's six DOFs, then each ring node's ux, uy, uz (kRingBase on).
constexpr Index kRingBase = 6;
std::vector<Index> disk_dofs(Index node, const std::optional<CasingRing>& ring) {
  std::vector<Index> d;
  for (int i = 0; i < kDofsPerNode; ++i) d.push_back(node * kDofsPerNode + i);
  if (ring)
    for (Index r : ring->nodes()) {
      if (r == node)
        throw ModelError(fmt::format("the casing ring holds the disk node (position {})", node));
      for (Dof k : {Dof::Ux, Dof::Uy, Dof::Uz}) d.push_back(global_dof(r, k));
    }
  return d;
}

}  // namespace

BladedDisk::BladedDisk(std::string name, Index node, BladedDiskParameters parameters,
                       std::optional<CasingRing> ring)
    : ForceElement(std::move(name), disk_dofs(node, ring)),
      p_(std::move(parameters)),
      law_{p_.stiffness, p_.exponent, p_.force_table, p_.contact_damping},
      ring_(std::move(ring)) {
  RubStripParameters wear = p_.wear;
  if (wear.radius == 0) wear.radius = p_.casing_radius;
  strip_ = RubStrip(wear, "bladed disk");
  if (ring_) {
    for (double a : ring_->angles()) {
      ring_change_.push_back(p_.profile.round() ? 0.0 : p_.profile.at(a).change);
      ring_least_change_ = std::min(ring_least_change_, ring_change_.back());
    }
  }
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
  if (p_.flexible) p_.flexible->check(0.0);
  sin_incidence_ = std::sin(p_.plow.incidence);
  cos_incidence_ = p_.plow.axial_force ? std::cos(p_.plow.incidence) : 0.0;
}

Eigen::Vector2d BladedDisk::blade_direction(double cos_psi, double sin_psi, int j) const {
  const Eigen::Vector2d& o = offsets_[static_cast<std::size_t>(j)];
  return {cos_psi * o.x() - sin_psi * o.y(), sin_psi * o.x() + cos_psi * o.y()};
}

std::vector<Eigen::Triplet<double>> BladedDisk::own_mass() const {
  std::vector<Eigen::Triplet<double>> m;
  if (!p_.flexible) return m;
  const double mass = p_.flexible->modal_mass;
  for (int j = 0; j < p_.blades; ++j)
    for (int k = 0; k < 2; ++k) {
      const Index own = first_own_dof() + 2 * j + k;
      m.emplace_back(own, own, mass);
      m.emplace_back(own, kX + k, mass);
      m.emplace_back(kX + k, own, mass);
    }
  return m;
}

std::vector<std::string> BladedDisk::step_warnings(const KinematicState& start, double h,
                                                   bool undamped_scheme) const {
  std::vector<std::string> out = strip_.step_warnings(
      fmt::format("bladed disk \"{}\"'s rub strip", name()), h, law_, start.speed * p_.tip_radius);
  if (p_.flexible && undamped_scheme) {
    // Average acceleration has no numerical damping: a stiff spring turning with the rotor, far
    // beyond the step, can grow under it (theory.md §6.11).
    const double span = std::sqrt(p_.flexible->radial_stiffness / p_.flexible->modal_mass);
    if (span * h > 100)
      out.push_back(fmt::format(
          "bladed disk \"{}\": its flexible blades' span mode ({:.4g} Hz) is {:.0f} times the "
          "step's rate: with scheme = \"newmark\" a stiff spring turning with the rotor can "
          "grow; use scheme = \"generalized-alpha\" (rho_infinity <= 0.9) or a softer "
          "radial_stiffness",
          name(), span / (2 * std::numbers::pi), span * h));
  }
  return out;
}

Vector BladedDisk::own_dof_report(const KinematicState& state, const Vector& own) const {
  if (own.size() != own_dof_count())
    throw ModelError(fmt::format("bladed disk \"{}\": expected {} tip deflections, got {}", name(),
                                 own_dof_count(), own.size()));
  if (!p_.flexible) return Vector();
  Vector eta(p_.blades);
  const double cp = std::cos(state.angle), sp = std::sin(state.angle);
  for (int j = 0; j < p_.blades; ++j) {
    const Eigen::Vector2d dir = blade_direction(cp, sp, j);
    eta[j] = own.segment<2>(2 * j).dot(Eigen::Vector2d(-dir.y(), dir.x()));
  }
  return eta;
}

BladedDisk::TipOnCasing BladedDisk::tip_on_casing(const Vector& q, const Vector& qdot,
                                                  const Eigen::Vector2d& dir, int j,
                                                  const Vector* wear) const {
  TipOnCasing t;
  t.tip = Eigen::Vector2d(q[kX], q[kY]) + p_.tip_radius * dir - p_.casing_offset;
  t.velocity = Eigen::Vector2d(qdot[kX], qdot[kY]);
  if (p_.flexible) {  // the tip's deflection from where a rigid blade's would be
    t.tip += q.segment<2>(first_own_dof() + 2 * j);
    t.velocity += qdot.segment<2>(first_own_dof() + 2 * j);
  }
  if (ring_) {
    // The casing under the tip moves with the ring's chord at the blade's angle β.
    t.share = ring_->at(std::atan2(dir.y(), dir.x()));
    const Index a = kRingBase + 3 * static_cast<Index>(t.share.a);
    const Index b = kRingBase + 3 * static_cast<Index>(t.share.b);
    const double s = t.share.s;
    t.tip -= (1 - s) * q.segment<2>(a) + s * q.segment<2>(b);
    t.velocity -= (1 - s) * qdot.segment<2>(a) + s * qdot.segment<2>(b);
    t.shape.change = (1 - s) * ring_change_[t.share.a] + s * ring_change_[t.share.b];
  } else if (!p_.profile.round()) {
    t.shape = p_.profile.at(std::atan2(t.tip.y(), t.tip.x()));
  }
  if (wear) {  // the strip's depth at β (it does not move with q), or all of it (immediate)
    t.worn = strip_.force_depth(*wear, std::atan2(dir.y(), dir.x()));
    t.shape.change += t.worn;
  }
  return t;
}

std::vector<BladedDisk::BladeContact> BladedDisk::blade_contacts(const KinematicState& state,
                                                                 const Vector& q,
                                                                 const Vector& qdot) const {
  std::vector<BladeContact> out;
  const double cp = std::cos(state.angle), sp = std::sin(state.angle);
  for (int j = 0; j < p_.blades; ++j) {
    BladeContact c;
    c.angle = state.angle + p_.blade_phase + 2.0 * std::numbers::pi * j / p_.blades;
    const Eigen::Vector2d dir = blade_direction(cp, sp, j);
    const TipOnCasing on = tip_on_casing(q, qdot, dir, j, nullptr);
    c.penetration = on.tip.norm() - p_.casing_radius - on.shape.change;
    if (c.penetration > 0 && p_.plowing && state.speed > 0) {
      // As evaluate_blades: a flexible blade's tip speed and eq. (9)'s term with its rate η̇.
      double eta_rate = 0;
      if (p_.flexible) {
        const Index own = first_own_dof() + 2 * j;
        eta_rate = qdot.segment<2>(own).dot(Eigen::Vector2d(-dir.y(), dir.x())) -
                   state.speed * q.segment<2>(own).dot(dir);
      }
      const double v = state.speed * p_.tip_radius + eta_rate;
      double gamma = p_.plow.incidence;
      if (p_.plow.vibratory_incidence)
        gamma -= (qdot[kRy] * dir.x() - qdot[kRx] * dir.y()) / state.speed +
                 (q[kRy] * dir.y() + q[kRx] * dir.x()) * eta_rate / (p_.tip_radius * state.speed);
      c.plowing_force = p_.plow.coefficient * v * v * gamma * p_.plow.chord * c.penetration;
    }
    out.push_back(c);
  }
  return out;
}

namespace {

// One blade's load on the disk node (ux, uy, uz, rx, ry, rz) and its derivatives with respect
// to the tip's in-plane motion relative to the casing (u, u̇), the disk's tilt rates (ṙx, ṙy)
// and its twist rate ṙz; for a flexible blade, also with respect to its own deflection and rate
// beyond the tip's motion (d, ḋ: the plowing speed and incidence) and the disk's tilts (rx, ry).
struct BladeLoad {
  Eigen::Matrix<double, 6, 1> force;
  Eigen::Matrix<double, 6, 2> du, dud, drd, dd, ddd, dtilt;
  Eigen::Matrix<double, 6, 1> dwz;
  void clear(bool own) {
    force.setZero();
    for (auto* m : {&du, &dud, &drd}) m->setZero();
    if (own)
      for (auto* m : {&dd, &ddd, &dtilt}) m->setZero();
    dwz.setZero();
  }
};

// Adds a blade's load: on the disk node's rows; on a flexible blade's own rows (`own`, −1 for
// a rigid blade), which take the in-plane tip force; and, on a casing ring, the reaction −w F
// on the translations of the ring nodes under the tip (weights w: 1 − s and s). The tip moves
// with u, with its own d and with −w u of the ring nodes.
void scatter(const BladeLoad& l, const CasingRing::Share* share, Index ring_base, Index own,
             ForceContribution& out) {
  if (share == nullptr && own < 0) {  // a rigid blade on a rigid casing: the disk's rows only
    out.force.head<6>() += l.force;
    out.d_force_d_q.block<6, 2>(0, 0) += l.du;
    out.d_force_d_qdot.block<6, 2>(0, 0) += l.dud;
    out.d_force_d_qdot.block<6, 2>(0, 3) += l.drd;
    out.d_force_d_qdot.block<6, 1>(0, 5) += l.dwz;
    return;
  }
  struct Entry {
    Index local;  // row or column position in the element's DOFs
    int load;     // the load's row, or the tip's direction (x, y)
    double weight;
  };
  std::array<Entry, 14> rows{};
  std::array<Entry, 8> tip{};  // where the tip's position and velocity come from
  std::size_t nr = 0, nt = 0;
  for (int r = 0; r < 6; ++r) rows[nr++] = {r, r, 1.0};
  for (int k = 0; k < 2; ++k) tip[nt++] = {kX + k, k, 1.0};
  if (own >= 0)
    for (int k = 0; k < 2; ++k) {
      rows[nr++] = {own + k, k, 1.0};
      tip[nt++] = {own + k, k, 1.0};
    }
  if (share != nullptr) {
    const std::array<std::pair<Index, double>, 2> nodes = {
        std::pair{ring_base + 3 * static_cast<Index>(share->a), 1 - share->s},
        std::pair{ring_base + 3 * static_cast<Index>(share->b), share->s}};
    for (const auto& [at, w] : nodes) {
      for (int c = 0; c < 3; ++c) {
        rows[nr++] = {at + c, c, -w};
        if (std::find(out.touched.begin(), out.touched.end(), at + c) == out.touched.end())
          out.touched.push_back(at + c);
      }
      for (int k = 0; k < 2; ++k) tip[nt++] = {at + k, k, -w};
    }
  }
  for (std::size_t i = 0; i < nr; ++i) {
    const auto [row, r, wr] = rows[i];
    out.force[row] += wr * l.force[r];
    for (std::size_t j = 0; j < nt; ++j) {
      const auto [col, k, wc] = tip[j];
      out.d_force_d_q(row, col) += wr * wc * l.du(r, k);
      out.d_force_d_qdot(row, col) += wr * wc * l.dud(r, k);
    }
    for (int k = 0; k < 2; ++k) {
      out.d_force_d_qdot(row, kRx + k) += wr * l.drd(r, k);
      if (own < 0) continue;
      out.d_force_d_q(row, own + k) += wr * l.dd(r, k);
      out.d_force_d_qdot(row, own + k) += wr * l.ddd(r, k);
      out.d_force_d_q(row, kRx + k) += wr * l.dtilt(r, k);
    }
    out.d_force_d_qdot(row, kRz) += wr * l.dwz[r];
  }
}

}  // namespace

void BladedDisk::do_evaluate(const KinematicState& state, const Vector& q, const Vector& qdot,
                             ForceContribution& out) const {
  evaluate_blades(state, q, qdot, nullptr, out);
}

void BladedDisk::do_evaluate_in_state(const KinematicState& state, const Vector& q,
                                      const Vector& qdot, const Vector& element_state,
                                      ForceContribution& out) const {
  evaluate_blades(state, q, qdot, strip_.wears() ? &element_state : nullptr, out);
}

void BladedDisk::advance_state(const KinematicState& state, const Vector& q, const Vector& qdot,
                               double h, const Vector& accepted, Vector& next) const {
  next = accepted;
  if (!strip_.wears()) return;
  // Each tip in contact at the step's end wears the strip at its angle; the wear's work is the
  // elastic energy of the penetration it removed, from the accepted depths to the new ones.
  const double cp = std::cos(state.angle), sp = std::sin(state.angle);
  struct Touch {
    double angle, raw;
  };
  std::vector<Touch> touches;
  for (int j = 0; j < p_.blades; ++j) {
    const Eigen::Vector2d dir = blade_direction(cp, sp, j);
    const TipOnCasing on = tip_on_casing(q, qdot, dir, j, &accepted);
    const double rp = on.tip.norm() - p_.casing_radius - on.shape.change;
    const double raw = rp + on.worn;  // into the unworn strip
    if (!(raw > strip_.depth(accepted, std::atan2(dir.y(), dir.x())))) continue;  // no new wear
    const Eigen::Vector2d er = on.tip.normalized(), et(-er.y(), er.x());
    const Eigen::Vector2d tip_velocity = on.velocity + (state.speed + qdot[kRz]) * p_.tip_radius *
                                                           Eigen::Vector2d(-dir.y(), dir.x());
    const double n = rp > 0 ? law_.at(rp, er.dot(tip_velocity)).force : 0.0;
    const double angle = std::atan2(dir.y(), dir.x());
    strip_.wear(angle, raw, n, et.dot(tip_velocity), h, next);
    touches.push_back({angle, raw});
  }
  double work = 0;
  for (const Touch& t : touches)
    work += law_.potential(t.raw - strip_.force_depth(accepted, t.angle)) -
            law_.potential(t.raw - strip_.force_depth(next, t.angle));
  next[next.size() - 1] += work;
}

void BladedDisk::evaluate_blades(const KinematicState& state, const Vector& q, const Vector& qdot,
                                 const Vector* wear, ForceContribution& out) const {
  using Vec2 = Eigen::Vector2d;
  using Mat2 = Eigen::Matrix2d;
  const Mat2 J = (Mat2() << 0, -1, 1, 0).finished();
  const Vec2 u(q[kX], q[kY]);
  const double mu = state.speed > 0 ? p_.friction(state.time) : 0.0;  // against spin: needs spin
  const double rb = p_.tip_radius, w = state.speed, rc = p_.casing_radius;
  const double cp = std::cos(state.angle), sp = std::sin(state.angle);
  double nearest = rc + p_.profile.min_change();  // no tip inside this radius touches
  if (ring_) {
    // A tip touches only beyond R_c + min Δ − max |u_ring|: the ring may come closer.
    double reach = 0;
    for (std::size_t i = 0; i < ring_->size(); ++i)
      reach = std::max(reach, q.segment<2>(kRingBase + 3 * static_cast<Index>(i)).squaredNorm());
    nearest = std::max(0.0, rc + ring_least_change_ - std::sqrt(reach));
  }
  if (ring_ || p_.flexible)
    for (Index i = 0; i < 6; ++i) out.touched.push_back(i);
  if (p_.flexible) add_blade_springs(state, q, qdot, out);
  BladeLoad load;
  for (int j = 0; j < p_.blades; ++j) {
    const Vec2 dir = blade_direction(cp, sp, j);
    const double cb = dir.x(), sb = dir.y();
    const Index own = p_.flexible ? first_own_dof() + 2 * j : -1;
    Vec2 tip = u + rb * dir - p_.casing_offset;
    if (own >= 0) tip += q.segment<2>(own);
    if (!(tip.squaredNorm() > nearest * nearest)) continue;  // most blades are clear: no root
    const TipOnCasing on = tip_on_casing(q, qdot, dir, j, wear);
    tip = on.tip;
    const CasingRing::Share& share = on.share;
    const CasingProfile::Value& shape = on.shape;
    const Vec2 tip_velocity = on.velocity + (w + qdot[kRz]) * rb * Vec2(-sb, cb);
    const double dist = tip.norm();
    // An out-of-round casing: r_p = |p| − R_c − Δ(θ) and ν = ∂r_p/∂u = e_r − (Δ′/|p|) e_t (the
    // radial gap's, theory.md §6.1); round, or on a ring (Δ at β, not at p's angle): ν = e_r.
    const double rp = dist - rc - shape.change;
    if (!(rp > 0)) continue;
    const Vec2 er = tip / dist, et = J * er;
    const Mat2 der = (Mat2::Identity() - er * er.transpose()) / dist;  // ∂e_r/∂u
    const double lean = shape.slope / dist;
    const Vec2 nu = lean == 0 ? er : Vec2(er - lean * et);
    const Mat2 dnu =
        lean == 0 ? der : Mat2(der + (lean / dist) * et * er.transpose() - lean * J * der);
    const Vec2 eb(-sb, cb);  // the blade's direction of motion
    // The tip's velocity u̇ + (Ω + ṙz) R_b e_β (relative to the casing) and its radial speed
    // into the casing ṙ_p.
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
    load.clear(own >= 0);
    out.dissipated_power += law.dissipated_power;
    if (mu != 0) {
      f += -mu * n * et;
      df_du += -mu * (et * dn_du.transpose() + n * J * der);
      df_dud += -mu * et * dn_dud.transpose();
      df_dwz += -mu * dn_dwz * et;
      // Power of friction: μ N times the tip's slip speed along e_t.
      out.dissipated_power += mu * n * et.dot(tip_velocity);
    }
    Mat2 df_dd = Mat2::Zero(), df_ddd = Mat2::Zero(), df_dtilt = Mat2::Zero();  // flexible
    if (p_.plowing && w > 0) {
      // A flexible blade passes at β̇ = Ω + η̇/R_b, η̇ = ḋ·e_β − Ω d·e_r its tangential rate in
      // the rotating frame: the tip speed V = Ω R_b + η̇, and the paper's eq. (9) adds
      // −(ry sin β + rx cos β) η̇ / (Ω R_b) to the incidence.
      double eta_rate = 0, tilt = 0;
      if (own >= 0) {
        eta_rate = qdot.segment<2>(own).dot(eb) - w * q.segment<2>(own).dot(dir);
        tilt = q[kRy] * sb + q[kRx] * cb;
      }
      const double v = w * rb + eta_rate;
      double gamma = p_.plow.incidence, dgamma_deta = 0;
      Vec2 dgamma = Vec2::Zero();  // ∂γ_t/∂(ṙx, ṙy)
      Vec2 dgamma_dtilt = Vec2::Zero();
      if (p_.plow.vibratory_incidence) {
        gamma -= (qdot[kRy] * cb - qdot[kRx] * sb) / w;
        dgamma = Vec2(sb / w, -cb / w);
        gamma -= tilt * eta_rate / (rb * w);
        dgamma_deta = -tilt / (rb * w);
        dgamma_dtilt = -eta_rate / (rb * w) * Vec2(cb, sb);
      }
      const double base = p_.plow.coefficient * p_.plow.chord;
      const double scale = base * v * v;  // f = scale γ r_p
      const double fp = scale * gamma * rp;
      const Vec2 dfp_du = scale * gamma * nu;  // ∂r_p/∂u = ν
      const Vec2 dfp_drd = scale * rp * dgamma;
      const double dfp_deta = base * rp * (2 * v * gamma + v * v * dgamma_deta);
      const Vec2 dfp_dd = -w * dfp_deta * dir, dfp_ddd = dfp_deta * eb;
      const Vec2 dfp_dtilt = scale * rp * dgamma_dtilt;
      const double sg = sin_incidence_, cg = cos_incidence_;
      // Circumferential part against rotation: (f_x, f_y) = f sin γ₀ (sin β, −cos β) = −f sin γ₀
      // e_β.
      f += -fp * sg * eb;
      df_du += -sg * eb * dfp_du.transpose();
      df_drd += -sg * eb * dfp_drd.transpose();
      df_dd = -sg * eb * dfp_dd.transpose();
      df_ddd = -sg * eb * dfp_ddd.transpose();
      df_dtilt = -sg * eb * dfp_dtilt.transpose();
      // Axial part along +z and its moments about x and y (P12, P16, P17).
      const double fa = fp * cg;
      load.force[kZ] = fa;
      load.force[kRx] = fa * rb * sb;
      load.force[kRy] = -fa * rb * cb;
      const auto axial = [&](Eigen::Matrix<double, 6, 2>& m, const Vec2& dfp) {
        for (int k = 0; k < 2; ++k) {
          m(kZ, k) = cg * dfp[k];
          m(kRx, k) = cg * dfp[k] * rb * sb;
          m(kRy, k) = -cg * dfp[k] * rb * cb;
        }
      };
      axial(load.du, dfp_du);
      axial(load.drd, dfp_drd);
      if (own >= 0) {
        axial(load.dd, dfp_dd);
        axial(load.ddd, dfp_ddd);
        axial(load.dtilt, dfp_dtilt);
      }
      out.dissipated_power += fp * sg * eb.dot(tip_velocity);  // (Ω + ṙz) R_b + e_β·(u̇ + ḋ)
    }
    // Tip forces act at R_b (cos β, sin β) from the disk centre: torque M_z = R_b (cos β f_y − sin
    // β f_x).
    const Eigen::RowVector2d arm(-rb * sb, rb * cb);  // M_z = arm · f
    load.force[kX] = f.x();
    load.force[kY] = f.y();
    load.force[kRz] = arm * f;
    load.du.topRows<2>() = df_du;
    load.du.row(kRz) = arm * df_du;
    load.drd.topRows<2>() = df_drd;
    load.drd.row(kRz) = arm * df_drd;
    if (own >= 0) {
      load.dd.topRows<2>() = df_dd;
      load.dd.row(kRz) = arm * df_dd;
      load.ddd.topRows<2>() = df_ddd;
      load.ddd.row(kRz) = arm * df_ddd;
      load.dtilt.topRows<2>() = df_dtilt;
      load.dtilt.row(kRz) = arm * df_dtilt;
    }
    if (law.d_rate != 0) {
      load.dud.topRows<2>() = df_dud;
      load.dud.row(kRz) = arm * df_dud;
      load.dwz.head<2>() = df_dwz;
      load.dwz[kRz] = arm * df_dwz;
    }
    scatter(load, ring_ ? &share : nullptr, kRingBase, own, out);
  }
}

void BladedDisk::add_blade_springs(const KinematicState& state, const Vector& q, const Vector& qdot,
                                   ForceContribution& out) const {
  using Vec2 = Eigen::Vector2d;
  using Mat2 = Eigen::Matrix2d;
  const FlexibleBlade& blade = *p_.flexible;
  const double w = state.speed;
  // A Southwell coefficient below −ω₀²/Ω² leaves the tangential mode no stiffness at this speed.
  if (!(blade.frequency * blade.frequency + blade.southwell * w * w > 0))
    throw ModelError(fmt::format(
        "bladed disk \"{}\": at {} rad/s the flexible blades' Southwell coefficient {} leaves "
        "the tangential mode unstable (ω₀² + S Ω² ≤ 0)",
        name(), w, blade.southwell));
  if (!(blade.radial_stiffness > 100 * blade.modal_mass * w * w))
    throw ModelError(fmt::format(
        "bladed disk \"{}\": at {} rad/s the flexible blades' radial stiffness {} is not well "
        "above m Ω² = {} (100 times is needed): the blades would stretch under their spin",
        name(), w, blade.radial_stiffness, blade.modal_mass * w * w));
  // In the rotating frame the tip's deflection is η = d·e_β along the blade's motion and
  // ξ = d·e_r along its span, with the rates η̇ = ḋ·e_β − Ω ξ and ξ̇ = ḋ·e_r + Ω η; the
  // spring −k_t η e_β − k_r ξ e_r and the damping −c η̇ e_β act on d.
  const double kt = blade.tangential_stiffness(w), kr = blade.radial_stiffness;
  const double c = 2 * blade.damping_ratio * blade.modal_mass * blade.frequency_at(w);
  const double cp = std::cos(state.angle), sp = std::sin(state.angle);
  for (int j = 0; j < p_.blades; ++j) {
    const Index own = first_own_dof() + 2 * j;
    const Vec2 er = blade_direction(cp, sp, j), eb(-er.y(), er.x());
    const Vec2 d = q.segment<2>(own), v = qdot.segment<2>(own);
    const double eta = d.dot(eb), xi = d.dot(er), eta_rate = v.dot(eb) - w * xi;
    out.force.segment<2>(own) += -kt * eta * eb - kr * xi * er - c * eta_rate * eb;
    const Mat2 stiffness =
        -kt * eb * eb.transpose() - kr * er * er.transpose() + c * w * eb * er.transpose();
    out.d_force_d_q.block<2, 2>(own, own) += stiffness;
    out.d_force_d_qdot.block<2, 2>(own, own) += -c * eb * eb.transpose();
    out.touched.push_back(own);
    out.touched.push_back(own + 1);
  }
  out.active = true;  // the springs act whenever a blade is deflected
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
