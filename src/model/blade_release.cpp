#include "rubdyn/model/blade_release.hpp"

#include <fmt/format.h>

#include <numbers>

#include "rubdyn/core/error.hpp"
#include "rubdyn/elements/rigid_disk.hpp"

namespace rubdyn {

double BladeRelease::released_polar_inertia() const {
  return polar_inertia.value_or(mass * radius * radius);
}

double BladeRelease::released_diametral_inertia() const {
  return diametral_inertia.value_or(0.5 * mass * radius * radius);
}

Unbalance BladeRelease::unbalance() const {
  return {node, mass * radius, angle + std::numbers::pi, time};
}

RotorModel release_blade(const RotorModel& model, const BladeRelease& release) {
  const int id = model.nodes().at(static_cast<std::size_t>(release.node)).id;
  DiskProperties disk;
  bool found = false;
  std::vector<std::shared_ptr<const Element>> elements;
  for (const auto& e : model.elements()) {
    const auto* d = dynamic_cast<const RigidDisk*>(e.get());
    if (d == nullptr || d->nodes().front() != release.node) {
      elements.push_back(e);
      continue;
    }
    found = true;
    disk.mass += d->properties().mass;
    disk.polar_inertia += d->properties().polar_inertia;
    disk.diametral_inertia += d->properties().diametral_inertia;
  }
  if (!found)
    throw ModelError(
        fmt::format("a blade release at node {}: the node has no disk to lose it", id));
  const auto check = [&](double released, double held, const char* what) {
    if (!(released >= 0 && released < held))
      throw ModelError(fmt::format(
          "a blade release at node {}: the blade's {} ({:g}) must be >= 0 and below the disk's "
          "({:g})",
          id, what, released, held));
  };
  if (!(release.mass > 0))
    throw ModelError(fmt::format("a blade release at node {}: the blade's mass must be > 0", id));
  check(release.mass, disk.mass, "mass");
  check(release.released_polar_inertia(), disk.polar_inertia, "polar inertia");
  check(release.released_diametral_inertia(), disk.diametral_inertia, "diametral inertia");
  if (!(release.radius >= 0))
    throw ModelError(fmt::format("a blade release at node {}: the radius must be >= 0", id));
  disk.mass -= release.mass;
  disk.polar_inertia -= release.released_polar_inertia();
  disk.diametral_inertia -= release.released_diametral_inertia();
  elements.push_back(std::make_shared<RigidDisk>(release.node, disk));
  return RotorModel(model.name(), model.units(), model.nodes(), std::move(elements),
                    model.damping(), model.spools(), model.fixed_dofs(), model.rigid_links(),
                    model.rotor_frame(), model.constraints());
}

}  // namespace rubdyn
