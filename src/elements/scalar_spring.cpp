#include "rubdyn/elements/scalar_spring.hpp"

#include <fmt/format.h>
#include <cmath>

#include "rubdyn/core/error.hpp"

namespace rubdyn {
namespace {

std::vector<Index> spring_nodes(const ScalarDof& a, const std::optional<ScalarDof>& b) {
  if (!b || b->node == a.node) return {a.node};
  return {a.node, b->node};
}

}  // namespace

ScalarSpring::ScalarSpring(ScalarDof a, std::optional<ScalarDof> b, double stiffness,
                           double damping)
    : Element(spring_nodes(a, b)), a_(a), b_(b), stiffness_(stiffness), damping_(damping) {
  if (!std::isfinite(stiffness_) || !std::isfinite(damping_))
    throw ModelError("scalar spring: its stiffness and damping must be finite");
  local_a_ = static_cast<int>(a.dof);
  if (b) {
    if (b->node == a.node && b->dof == a.dof)
      throw ModelError(fmt::format(
          "scalar spring: both ends are DOF {} of node position {}: a spring needs two DOFs",
          dof_name(a.dof), a.node));
    local_b_ = (b->node == a.node ? 0 : kDofsPerNode) + static_cast<int>(b->dof);
  }
}

Matrix ScalarSpring::expand(double k) const {
  Matrix out = zero();
  out(local_a_, local_a_) += k;
  if (local_b_ >= 0) {
    out(local_b_, local_b_) += k;
    out(local_a_, local_b_) -= k;
    out(local_b_, local_a_) -= k;
  }
  return out;
}

}  // namespace rubdyn
