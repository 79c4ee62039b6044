#include "rubdyn/analysis/support_fuse.hpp"

#include <algorithm>
#include <functional>

#include "rubdyn/core/error.hpp"

namespace rubdyn {
namespace {

// The support's global DOFs (6 per node) that are integrated, and their local positions.
std::vector<Index> kept_dofs(const SpringDamper& support,
                             const std::function<bool(Index)>& integrated,
                             std::vector<Index>* positions = nullptr) {
  std::vector<Index> out;
  Index local = 0;
  for (Index node : support.nodes())
    for (int d = 0; d < kDofsPerNode; ++d, ++local) {
      const Index dof = node * kDofsPerNode + d;
      if (!integrated(dof)) continue;
      out.push_back(dof);
      if (positions) positions->push_back(local);
    }
  return out;
}

}  // namespace

SupportFuseDrop::SupportFuseDrop(std::string name, const SpringDamper& support, double failure,
                                 const std::function<bool(Index)>& integrated)
    : ForceElement(std::move(name), kept_dofs(support, integrated)),
      failure_(failure),
      time_(support.fuse() ? support.fuse()->time : 0.0),
      lost_(support.fuse() ? 1 - support.fuse()->residual : 0.0) {
  if (!support.fuse()) throw ModelError("a fuse's drop needs a support with a fuse");
  std::vector<Index> positions;
  kept_dofs(support, integrated, &positions);
  stiffness_ = support.stiffness()(positions, positions);
  damping_ = support.damping()(positions, positions);
}

std::vector<double> SupportFuseDrop::breakpoints() const {
  return time_ > 0 ? std::vector<double>{failure_ + time_} : std::vector<double>{};
}

double SupportFuseDrop::remaining(double t) const {
  if (t < failure_) return 1.0;
  const double rho = time_ > 0 ? std::min(1.0, (t - failure_) / time_) : 1.0;
  return 1 - lost_ * rho;
}

void SupportFuseDrop::do_evaluate(const KinematicState& state, const Vector& q, const Vector& qdot,
                                  ForceContribution& out) const {
  const double taken = 1 - remaining(state.time);  // (1 − r) ρ(t)
  if (taken == 0) return;
  out.force.noalias() = taken * (stiffness_ * q);
  out.force.noalias() += taken * (damping_ * qdot);
  out.d_force_d_q = taken * stiffness_;
  out.d_force_d_qdot = taken * damping_;
  out.active = true;
}

}  // namespace rubdyn
