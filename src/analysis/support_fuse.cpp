#include "rubdyn/analysis/support_fuse.hpp"

#include <algorithm>
#include <functional>

#include "rubdyn/core/error.hpp"

namespace rubdyn {
namespace {

// The positions, among the support's DOFs (6 per node), of those that are integrated.
std::vector<Index> kept_positions(const SpringDamper& support,
                                  const std::function<bool(Index)>& integrated) {
  std::vector<Index> out;
  for (std::size_t n = 0; n < support.nodes().size(); ++n)
    for (int d = 0; d < kDofsPerNode; ++d)
      if (integrated(support.nodes()[n] * kDofsPerNode + d))
        out.push_back(static_cast<Index>(n) * kDofsPerNode + d);
  return out;
}

// Their global DOFs.
std::vector<Index> global_dofs(const SpringDamper& support, const std::vector<Index>& positions) {
  std::vector<Index> out;
  for (Index p : positions)
    out.push_back(support.nodes()[static_cast<std::size_t>(p / kDofsPerNode)] * kDofsPerNode +
                  p % kDofsPerNode);
  return out;
}

}  // namespace

SupportFuseDrop::SupportFuseDrop(std::string name, const SpringDamper& support, double failure,
                                 const std::function<bool(Index)>& integrated)
    : SupportFuseDrop(std::move(name), support, failure, kept_positions(support, integrated)) {}

SupportFuseDrop::SupportFuseDrop(std::string name, const SpringDamper& support, double failure,
                                 const std::vector<Index>& positions)
    : ForceElement(std::move(name), global_dofs(support, positions)),
      stiffness_(support.stiffness()(positions, positions)),
      damping_(support.damping()(positions, positions)),
      failure_(failure),
      time_(support.fuse() ? support.fuse()->time : 0.0),
      lost_(support.fuse() ? 1 - support.fuse()->residual : 0.0) {
  if (!support.fuse()) throw ModelError("a fuse's drop needs a support with a fuse");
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
