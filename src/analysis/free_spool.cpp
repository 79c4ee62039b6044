#include "rubdyn/analysis/free_spool.hpp"

#include <fmt/format.h>

#include <algorithm>
#include <cmath>

#include "rubdyn/core/error.hpp"

namespace rubdyn {

std::vector<Index> spool_torsion_dofs(const LinearRotorSystem& linear, Index node,
                                      const RotorModel* model) {
  const std::string node_name =
      model ? fmt::format("node {}", model->nodes().at(static_cast<std::size_t>(node)).id)
            : fmt::format("the node at position {}", node);
  const auto describe = [model](Index dof) {
    return model ? model->describe_dof(dof) : fmt::format("DOF {}", dof);
  };
  const Index rz = global_dof(node, Dof::Rz);
  std::vector<Index> dofs;
  for (const auto& block : linear.blocks)
    if (std::find(block.begin(), block.end(), rz) != block.end())
      for (Index d : block)
        if (d % kDofsPerNode == static_cast<Index>(Dof::Rz)) dofs.push_back(d);
  if (dofs.empty()) dofs.push_back(rz);  // a DOF no matrix reaches is a block of its own
  Vector ones = Vector::Zero(linear.size());
  for (Index d : dofs) ones[d] = 1.0;
  const double inertia = ones.dot(linear.mass * ones);
  if (!(inertia > 0))
    throw ModelError(fmt::format(
        "a free spin needs polar inertia: the torsion of {} has none (give the disks and "
        "shaft a polar inertia, or a density)",
        node_name));
  // A rigid rotation must be free: K 1 = 0 and C 1 = 0 to round-off of the entries involved.
  // C may hold a share of M (Rayleigh's α M): it damps only the twist, whose rigid-body motion
  // the spool keeps at 0 (1ᵀ α M θ̇ = 0), not the spin.
  const Vector mass_row = linear.mass * ones;
  for (const SparseMatrix* m : {&linear.stiffness, &linear.damping}) {
    Vector held = *m * ones;
    if (m == &linear.damping && mass_row.squaredNorm() > 0)
      held -= (mass_row.dot(held) / mass_row.squaredNorm()) * mass_row;
    double scale = 0;
    for (Index d : dofs) scale = std::max(scale, std::abs(m->coeff(d, d)));
    Index worst = 0;  // the DOF that holds most: where the spring or damper is
    const double largest = held.size() ? held.cwiseAbs().maxCoeff(&worst) : 0.0;
    if (largest > 1e-9 * scale && largest > 0)
      throw ModelError(fmt::format(
          "a free spin needs the spool free in torsion, but the torsion of {} is held by a {} "
          "at {} (a torsional spring or damper to ground, or one coupling rz to other "
          "motions): remove it, or prescribe the speed",
          node_name, m == &linear.stiffness ? "stiffness" : "damping", describe(worst)));
  }
  return dofs;
}

FreeSpool::FreeSpool(const LinearRotorSystem& linear, std::vector<Index> spool,
                     std::vector<Index> local, std::vector<Unbalance> unbalances,
                     std::vector<std::pair<Index, Index>> unbalance_local, FreeSpin spin)
    : dofs_(std::move(spool)),
      local_(std::move(local)),
      unbalances_(std::move(unbalances)),
      unbalance_local_(std::move(unbalance_local)),
      spin_(std::move(spin)) {
  if (dofs_.size() != local_.size() || unbalances_.size() != unbalance_local_.size())
    throw ModelError("FreeSpool: one position per DOF and per unbalance expected");
  if (!(spin_.initial_speed >= 0) || !std::isfinite(spin_.initial_speed))
    throw ModelError(
        fmt::format("a free spin starts at a speed >= 0 rad/s, got {}", spin_.initial_speed));
  const SpoolTorques& t = spin_.torques;
  if (!(t.drag_constant >= 0 && t.drag_linear >= 0 && t.drag_quadratic >= 0))
    throw ModelError(fmt::format("the drag coefficients must be >= 0, got {}, {}, {}",
                                 t.drag_constant, t.drag_linear, t.drag_quadratic));
  Vector ones = Vector::Zero(linear.size());
  for (Index d : dofs_) ones[d] = 1.0;
  const Vector row_sums = linear.mass * ones;
  polar_inertia_ = ones.dot(row_sums);
  if (!(polar_inertia_ > 0)) throw ModelError("a free spin needs a spool with polar inertia");
  for (Index d : dofs_) share_.push_back(row_sums[d] / polar_inertia_);
  for (Index p : local_)
    if (p >= 0) {
      if (p >= static_cast<Index>(on_spool_.size()))
        on_spool_.resize(static_cast<std::size_t>(p) + 1);
      on_spool_[static_cast<std::size_t>(p)] = true;
    }
  reset();
}

void FreeSpool::reset() {
  accepted_ = SpoolState{};
  accepted_.speed = spin_.initial_speed;
  set_torques(accepted_, 0.0, 0.0);
  accepted_.acceleration = accepted_.torque.total() / polar_inertia_;
  acceleration_before_settle_ = accepted_.acceleration;
  trial_ = accepted_;
  trial_active_ = false;
}

void FreeSpool::continue_from(const SpoolState& state) {
  accepted_ = state;
  trial_ = state;
  trial_active_ = false;
  acceleration_before_settle_ = state.acceleration;
}

KinematicState FreeSpool::kinematics(double t) const {
  const SpoolState& s = trial_active_ && t > accepted_.time ? trial_ : accepted_;
  return {t, s.angle, s.speed, s.acceleration};
}

double FreeSpool::remove_rigid_share(Vector& g) const {
  if (!spin_.torques.interactions) return 0.0;
  double torque = 0;
  for (Index p : local_)
    if (p >= 0) torque += g[p];
  if (torque == 0.0) return 0.0;
  for (std::size_t i = 0; i < local_.size(); ++i)
    if (local_[i] >= 0) g[local_[i]] -= share_[i] * torque;
  return torque;
}

double FreeSpool::unbalance_torque(double t, double angle, const Vector& a, bool at_state) const {
  // The shaft accelerates each unbalance mass along e_t: the reaction is −U e_t · ü.
  double torque = 0;
  for (std::size_t k = 0; k < unbalances_.size(); ++k) {
    const Unbalance& u = unbalances_[k];
    const auto [x, y] = unbalance_local_[k];
    // A trial step that ends on the onset takes the left limit, as the integrator's forces do.
    const bool present = at_state ? t >= u.onset : t > u.onset;
    if (!present || x < 0 || y < 0 || a.size() == 0) continue;
    const double theta = angle + u.phase;
    torque -= u.amount * (-std::sin(theta) * a[x] + std::cos(theta) * a[y]);
  }
  return torque;
}

void FreeSpool::set_torques(SpoolState& s, double interactions, double unbalance) const {
  const SpoolTorques& t = spin_.torques;
  s.torque.interactions = interactions;
  s.torque.unbalance = unbalance;
  s.torque.drag = t.drag(s.speed);
  s.torque.versus_speed = t.versus_speed ? (*t.versus_speed)(s.speed) : 0.0;
  s.torque.versus_time = t.versus_time ? (*t.versus_time)(s.time) : 0.0;
}

void FreeSpool::predict(double t0, double t1) {
  (void)t0;
  const double h = t1 - accepted_.time;
  trial_ = accepted_;
  trial_.time = t1;
  trial_.speed = accepted_.speed + h * accepted_.acceleration;
  trial_.angle = accepted_.angle + h * accepted_.speed + 0.5 * h * h * accepted_.acceleration;
  trial_active_ = true;
}

double FreeSpool::update(double t0, double t1, const Vector& q1, const Vector& v1, const Vector& a1,
                         Vector& g1, const NonlinearTangent* tangent, CouplingBorder* border) {
  (void)t0;
  const double h = t1 - accepted_.time;
  const SpoolState before = trial_;
  const double interactions = remove_rigid_share(g1);
  const double unbalance = unbalance_torque(t1, trial_.angle, a1, false);
  // Ω₁ = Ω₀ + h/2 (Ω̇₀ + T(Ω₁)/J) by Newton's method in Ω₁ (the speed-dependent torques).
  const SpoolTorques& t = spin_.torques;
  const double w0 = accepted_.speed, wd0 = accepted_.acceleration, j = polar_inertia_;
  double w = trial_.speed;
  for (int it = 0; it < 20; ++it) {
    trial_.speed = w;
    set_torques(trial_, interactions, unbalance);
    const double slope = t.drag_slope(w) + (t.versus_speed ? t.versus_speed->slope(w) : 0.0);
    const double residual = w - w0 - 0.5 * h * (wd0 + trial_.torque.total() / j);
    const double next = w - residual / (1 - 0.5 * h * slope / j);
    const bool done = std::abs(next - w) <= 1e-15 * std::max({std::abs(w), std::abs(w0), 1e-300});
    w = next;
    if (done) break;
  }
  trial_.speed = w;
  set_torques(trial_, interactions, unbalance);
  trial_.acceleration = trial_.torque.total() / j;
  trial_.angle = accepted_.angle + 0.5 * h * (w0 + w);
  if (border != nullptr)
    fill_border(h, q1, v1, t.drag_slope(w) + (t.versus_speed ? t.versus_speed->slope(w) : 0.0),
                tangent, *border);
  const double scale = std::max({std::abs(w0), std::abs(w), std::abs(h * wd0), 1e-300});
  return std::max(std::abs(trial_.speed - before.speed),
                  h * std::abs(trial_.acceleration - before.acceleration)) /
         scale;
}

void FreeSpool::fill_border(double h, const Vector& q1, const Vector& v1, double drive_slope,
                            const NonlinearTangent* tangent, CouplingBorder& border) const {
  if (gyroscopic_.rows() != q1.size()) return;  // built without the matrices
  // The interaction torque's sensitivity to the step, Σ over the spool's rows of ∂g/∂q, ∂g/∂q̇.
  torque_q_.clear();
  torque_v_.clear();
  if (tangent != nullptr && spin_.torques.interactions) {
    const auto on_spool = [this](Index row) {
      return row < static_cast<Index>(on_spool_.size()) && on_spool_[static_cast<std::size_t>(row)];
    };
    for (const auto& e : tangent->d_q)
      if (on_spool(e.row())) torque_q_.emplace_back(e.col(), e.value());
    for (const auto& e : tangent->d_qdot)
      if (on_spool(e.row())) torque_v_.emplace_back(e.col(), e.value());
  }
  // 1. The spin: σ = Ω̇₁ moves Ω₁ by h/2 δσ and ψ₁ by h²/4 δσ (the trapezoidal rule), so the
  //    residual moves by s = h/2 G q̇₁ + Kst q₁ + Σ U ê, ê = e_t − Ω h e_r − (Ω h)²/4 e_t − Ω̇ h²/4
  //    e_r (the last from the unbalance force U (Ω² e_r − Ω̇ e_t)); and σ = T / J follows the
  //    reaction −U e_t · ü and the interaction torques, through the speed-dependent torques'
  //    factor 1 / (1 − h T′(Ω) / 2J).
  CouplingBorder::Term& spin = border.add();
  spin.s.noalias() = spin_acceleration_ * q1;  // into the caller's buffer, reused each step
  spin.s.noalias() += (0.5 * h) * (gyroscopic_ * v1);
  const double j = polar_inertia_ * (1 - 0.5 * h * drive_slope / polar_inertia_);
  const double wh = trial_.speed * h, ah = trial_.acceleration * h * h / 4;
  for (std::size_t k = 0; k < unbalances_.size(); ++k) {
    const Unbalance& u = unbalances_[k];
    const auto [x, y] = unbalance_local_[k];
    if (!(trial_.time > u.onset) || x < 0 || y < 0) continue;
    const double a = trial_.angle + u.phase;
    const double et[2] = {-std::sin(a), std::cos(a)}, er[2] = {std::cos(a), std::sin(a)};
    const Index dofs[2] = {x, y};
    for (int i = 0; i < 2; ++i) {
      spin.s[dofs[i]] += u.amount * ((1 - wh * wh / 4) * et[i] - (wh + ah) * er[i]);
      spin.c_a.emplace_back(dofs[i], -u.amount * et[i] / j);
    }
  }
  for (const auto& [col, value] : torque_q_) spin.c_q.emplace_back(col, value / j);
  for (const auto& [col, value] : torque_v_) spin.c_v.emplace_back(col, value / j);
  if (spin.c_q.empty() && spin.c_v.empty() && spin.c_a.empty()) border.count--;
  // 2. The rigid-body share the spool takes, g_i − w_i T: the tangent of the force elements is
  //    that of g, so the residual moves by w δT besides, with δT from the same spool rows.
  if (torque_q_.empty() && torque_v_.empty()) return;
  CouplingBorder::Term& share = border.add();
  share.s.setZero(q1.size());
  for (std::size_t i = 0; i < local_.size(); ++i)
    if (local_[i] >= 0) share.s[local_[i]] = share_[i];
  share.c_q = torque_q_;
  share.c_v = torque_v_;
}

void FreeSpool::set_coupling_matrices(SparseMatrix gyroscopic, SparseMatrix spin_acceleration) {
  gyroscopic_ = std::move(gyroscopic);
  spin_acceleration_ = std::move(spin_acceleration);
}

void FreeSpool::settle(double t, const Vector& q, const Vector& v, const Vector& a, Vector& g) {
  (void)q;
  (void)v;
  accepted_.time = t;
  acceleration_before_settle_ = accepted_.acceleration;
  set_torques(accepted_, remove_rigid_share(g), unbalance_torque(t, accepted_.angle, a, true));
  accepted_.acceleration = accepted_.torque.total() / polar_inertia_;
  trial_active_ = false;
}

void FreeSpool::accept(double t1) {
  const double h = t1 - accepted_.time;
  const double mean_speed = 0.5 * (accepted_.speed + trial_.speed);
  const SpoolTorqueTerms &t0 = accepted_.torque, &t1_ = trial_.torque;
  SpoolTorqueTerms work = accepted_.work;
  const auto add = [&](double& w, double a, double b) { w += 0.5 * h * (a + b) * mean_speed; };
  add(work.interactions, t0.interactions, t1_.interactions);
  add(work.unbalance, t0.unbalance, t1_.unbalance);
  add(work.drag, t0.drag, t1_.drag);
  add(work.versus_speed, t0.versus_speed, t1_.versus_speed);
  add(work.versus_time, t0.versus_time, t1_.versus_time);
  accepted_ = trial_;
  accepted_.time = t1;
  accepted_.work = work;
  acceleration_before_settle_ = accepted_.acceleration;
  trial_active_ = false;
}

}  // namespace rubdyn
