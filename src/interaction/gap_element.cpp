#include "rubdyn/interaction/gap_element.hpp"

#include <fmt/format.h>
#include <cmath>

#include "rubdyn/core/error.hpp"

namespace rubdyn {
namespace {

const GapElementParameters& checked(const std::string& name, const GapElementParameters& p) {
  const auto fail = [&](const std::string& what) {
    throw ModelError(fmt::format("gap element \"{}\": {}", name, what));
  };
  if (!p.direction.allFinite() || p.direction.norm() == 0)
    fail("the direction must be a non-zero vector");
  if (!(p.closed_stiffness > 0)) fail("the closed stiffness KA must be > 0");
  if (!(p.open_stiffness >= 0)) fail("the open stiffness KB must be >= 0");
  if (p.open_stiffness > p.closed_stiffness)
    fail("the open stiffness KB must not exceed the closed stiffness KA");
  if (!std::isfinite(p.opening)) fail("the opening U0 must be a number");
  return p;
}

// The translations n has a component on: the only DOFs the element reads or loads.
std::vector<Index> gap_dofs(Index node, const Eigen::Vector3d& n) {
  std::vector<Index> dofs;
  for (int d = 0; d < 3; ++d)
    if (n[d] != 0) dofs.push_back(global_dof(node, static_cast<Dof>(d)));
  return dofs;
}

}  // namespace

GapElement::GapElement(std::string name, Index node, GapElementParameters parameters)
    : ForceElement(name, gap_dofs(node, checked(name, parameters).direction.normalized())),
      p_(std::move(parameters)),
      n_(p_.direction.normalized()) {
  for (Index d : dofs()) components_.push_back(n_[d % kDofsPerNode]);
}

double GapElement::compression(double closing) const {
  if (closing < p_.opening) return p_.open_stiffness * closing;
  return p_.closed_stiffness * (closing - p_.opening) + p_.open_stiffness * p_.opening;
}

void GapElement::do_evaluate(const KinematicState&, const Vector& q, const Vector&,
                             ForceContribution& out) const {
  const Index size = static_cast<Index>(components_.size());
  double closing = 0;
  for (Index i = 0; i < size; ++i) closing += components_[static_cast<std::size_t>(i)] * q[i];
  const bool closed = closing >= p_.opening;
  const double force = compression(closing);
  const double slope = closed ? p_.closed_stiffness : p_.open_stiffness;
  // f = −F n on the node; ∂f/∂q = −slope n nᵀ.
  for (Index i = 0; i < size; ++i) {
    const double ni = components_[static_cast<std::size_t>(i)];
    out.force[i] = -force * ni;
    for (Index j = 0; j < size; ++j)
      out.d_force_d_q(i, j) = -slope * ni * components_[static_cast<std::size_t>(j)];
  }
  out.active = force != 0;
  out.contacts = closed ? 1 : 0;
  out.max_penetration = closed ? closing - p_.opening : 0;
}

}  // namespace rubdyn
