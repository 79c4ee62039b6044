#include "rubdyn/analysis/energy_budget.hpp"

#include <algorithm>
#include <cmath>

#include "rubdyn/core/error.hpp"

namespace rubdyn {

EnergyBudgetTracker::EnergyBudgetTracker(const RotorTransientSystem& system)
    : system_(&system), breakpoints_(system.breakpoints()) {
  if (system_->free_spool() == nullptr)
    throw ModelError("an energy budget needs a free spin: a prescribed speed's drive is unknown");
}

bool EnergyBudgetTracker::at_breakpoint(double t) const {
  return std::any_of(breakpoints_.begin(), breakpoints_.end(), [t](double b) {
    return t > 0 && std::abs(b - t) <= 1e-12 * std::max(1.0, std::abs(t));
  });
}

void EnergyBudgetTracker::forces_at(const IntegratorState& s, bool left, Forces& out,
                                    bool before_accept) const {
  const FreeSpool& spool = *system_->free_spool();
  KinematicState k = system_->kinematics(s.time);
  double t = s.time;
  if (left) {  // the values the step that ends here used: a hair before t, and Ω̇ before the
    t -= 1e-12 * std::max(1.0, std::abs(t));  // restart there recomputed it
    k.time = t;
    k.acceleration = spool.acceleration_before_settle();
  }
  // Into the buffers of `out` (no allocation once they have their size: every step runs this).
  out.q = s.q;
  out.v = s.v;
  system_->external_force(k, out.f);
  out.g.setZero(system_->size());
  if (before_accept)
    system_->add_nonlinear_force_before_accept(t, s.q, s.v, out.g);
  else
    system_->add_nonlinear_force(t, s.q, s.v, out.g, nullptr);
  spool.remove_rigid_share(out.g);
  out.gyroscopic.noalias() = system_->varying_damping() * s.v;
  out.gyroscopic *= k.speed;
  out.spin_acceleration.noalias() = system_->varying_stiffness() * s.q;
  out.spin_acceleration *= k.acceleration;
  out.damping.noalias() = system_->damping() * s.v;
}

void EnergyBudgetTracker::set_energies(const IntegratorState& state) {
  product_.noalias() = system_->mass() * state.v;  // into a buffer: every step runs this
  kinetic_ = 0.5 * state.v.dot(product_);
  product_.noalias() = system_->stiffness() * state.q;
  strain_ = 0.5 * state.q.dot(product_);
}

void EnergyBudgetTracker::start(const IntegratorState& state) {
  forces_at(state, false, last_);
  sums_ = {};
  set_energies(state);
  const double w = system_->free_spool()->accepted().speed;
  initial_energy_ = kinetic_ + strain_ + 0.5 * system_->free_spool()->polar_inertia() * w * w;
}

void EnergyBudgetTracker::step(const IntegratorState& state) {
  // Δqᵀ (F₀ + F₁)/2 for each force F: with Newmark's average acceleration, Δq = h/2 (v₀ + v₁) and
  // Δv = h/2 (a₀ + a₁) make Δ(½ vᵀMv + ½ qᵀKq) equal the sum of these exactly.
  const bool breakpoint = at_breakpoint(state.time);
  // A force element's state (a strip's wear) changes at the accept: the step met the forces in
  // the state before it, and so does the next step's start, through the acceleration the step
  // ended with (no restart follows a state's change).
  const bool states = system_->has_force_states();
  forces_at(state, breakpoint, end_, states);
  dq_ = state.q - last_.q;
  const auto work = [this](const Vector& a, const Vector& b) {
    return 0.5 * (dq_.dot(a) + dq_.dot(b));
  };
  sums_.loads += work(last_.f, end_.f);
  sums_.interactions += work(last_.g, end_.g);
  sums_.damping += work(last_.damping, end_.damping);
  sums_.gyroscopic -= work(last_.gyroscopic, end_.gyroscopic);
  sums_.spin_acceleration -= work(last_.spin_acceleration, end_.spin_acceleration);
  if (breakpoint)
    forces_at(state, false, last_);
  else
    std::swap(last_, end_);
  set_energies(state);
}

void EnergyBudgetTracker::change_system(const RotorTransientSystem& before,
                                        const RotorTransientSystem& after,
                                        const IntegratorState& state) {
  // The same q̇ and Ω on the changed mass and inertia: what the rotor lost of its kinetic energy
  // the released part carries away. (The strain energy stays: K does not change.)
  const double w = after.free_spool()->accepted().speed;
  const double lost =
      0.5 * state.v.dot((before.mass() - after.mass()) * state.v) +
      0.5 * (before.free_spool()->polar_inertia() - after.free_spool()->polar_inertia()) * w * w;
  sums_.released += lost;
  system_ = &after;
  breakpoints_ = after.breakpoints();
  forces_at(state, false, last_);
  set_energies(state);
}

EnergyBudgetRow EnergyBudgetTracker::current() const {
  const FreeSpool& spool = *system_->free_spool();
  const SpoolState& s = spool.accepted();
  EnergyBudgetRow row = sums_;
  row.kinetic = kinetic_;
  row.strain = strain_;
  row.spin_kinetic = 0.5 * spool.polar_inertia() * s.speed * s.speed;
  row.interactions += s.work.interactions;
  row.unbalance_torque = s.work.unbalance;
  row.drive = s.work.drag + s.work.versus_speed + s.work.versus_time;
  const double works = row.loads + row.interactions + row.unbalance_torque + row.drive -
                       row.damping + row.gyroscopic + row.spin_acceleration;
  row.residual =
      row.kinetic + row.strain + row.spin_kinetic + row.released - initial_energy_ - works;
  return row;
}

}  // namespace rubdyn
