#include "rubdyn/analysis/rotor_transient_system.hpp"

#include <algorithm>

#include "rubdyn/analysis/static_analysis.hpp"

namespace rubdyn {

RotorTransientSystem::RotorTransientSystem(const LinearRotorSystem& linear, SpeedProfile speed,
                                           LoadSet loads,
                                           std::vector<std::shared_ptr<const ForceElement>> forces)
    : linear_(linear),
      speed_(std::move(speed)),
      loads_(std::move(loads)),
      forces_(std::move(forces)) {
  constant_ = Vector::Zero(linear_.size());
  if (!loads_.gravity.isZero(0.0)) constant_ += gravity_load(linear_, loads_.gravity);
  for (const NodalLoad& l : loads_.constant) constant_[l.dof] += l.value;
}

KinematicState RotorTransientSystem::kinematics(double t) const {
  return {t, speed_.angle(t), speed_.speed(t), speed_.acceleration(t)};
}

void RotorTransientSystem::external_force(double t, Vector& force) const {
  force = constant_;
  if (!loads_.unbalances.empty())
    add_unbalance_forces(loads_.unbalances, t, speed_.angle(t), speed_.speed(t),
                         speed_.acceleration(t), force);
}

bool RotorTransientSystem::add_nonlinear_force(double t, const Vector& q, const Vector& qdot,
                                               Vector& force, NonlinearTangent* tangent) const {
  if (forces_.empty()) return false;
  const KinematicState state = kinematics(t);
  ForceContribution c;
  bool any = false;
  Vector ql, vl;
  for (const auto& e : forces_) {
    const auto& dofs = e->dofs();
    const auto n = static_cast<Index>(dofs.size());
    ql.resize(n);
    vl.resize(n);
    for (Index i = 0; i < n; ++i) {
      ql[i] = q[dofs[i]];
      vl[i] = qdot[dofs[i]];
    }
    e->evaluate(state, ql, vl, c);
    if (!c.active) continue;
    any = true;
    for (Index i = 0; i < n; ++i) force[dofs[i]] += c.force[i];
    if (tangent == nullptr) continue;
    for (Index i = 0; i < n; ++i)
      for (Index j = 0; j < n; ++j) {
        if (c.d_force_d_q(i, j) != 0)
          tangent->d_q.emplace_back(dofs[i], dofs[j], c.d_force_d_q(i, j));
        if (c.d_force_d_qdot(i, j) != 0)
          tangent->d_qdot.emplace_back(dofs[i], dofs[j], c.d_force_d_qdot(i, j));
      }
  }
  return any;
}

std::vector<std::pair<Index, Index>> RotorTransientSystem::nonlinear_pattern() const {
  std::vector<std::pair<Index, Index>> p;
  for (const auto& e : forces_)
    for (Index i : e->dofs())
      for (Index j : e->dofs()) p.emplace_back(i, j);
  return p;
}

std::vector<double> RotorTransientSystem::breakpoints() const {
  std::vector<double> b = speed_.corners();
  for (const Unbalance& u : loads_.unbalances) b.push_back(u.onset);
  std::sort(b.begin(), b.end());
  b.erase(std::unique(b.begin(), b.end()), b.end());
  return b;
}

}  // namespace rubdyn
