#include "rubdyn/study/run.hpp"

#include <fmt/format.h>

#include <algorithm>
#include <numbers>

#include "rubdyn/core/error.hpp"
#include "rubdyn/core/units.hpp"

namespace rubdyn {

namespace {

// The study reader's rules for the transient settings, for studies built or edited in code.
void check_settings(const TransientSettings& t, const std::string& owner) {
  const auto fail = [&](const std::string& why) {
    throw ModelError(fmt::format("{}: {}", owner, why));
  };
  if (!(t.duration > 0)) fail(fmt::format("the duration must be > 0 s, got {}", t.duration));
  if (!(t.control.time_step > 0 && t.control.time_step <= t.duration))
    fail(fmt::format("expected a time step in (0, duration = {} s], got {}", t.duration,
                     t.control.time_step));
  if (t.record_every < 1) fail(fmt::format("record every >= 1 step, got {}", t.record_every));
}

}  // namespace

void check_study(const Study& study) {
  check_settings(study.transient, fmt::format("study \"{}\"", study.title));
  build_interactions(study, *effective_model(study));  // the model's and elements' own rules
}

StudySystem build(const Study& study) {
  check_settings(study.transient, fmt::format("study \"{}\"", study.title));
  StudySystem out;
  out.model = effective_model(study);
  out.linear = std::make_shared<const LinearRotorSystem>(
      build_linear_system(*out.model, {study.spin_acceleration_form}));
  out.interactions = build_interactions(study, *out.model);
  // DOFs a given initial state moves are integrated even if no load or element reaches them.
  const TransientSettings& t = study.transient;
  std::vector<Index> moving;
  if (t.initial == TransientSettings::Initial::Given) {
    const Index n = out.model->dof_count();
    if (t.q0.size() != n || t.v0.size() != n)
      throw ModelError(fmt::format(
          "study \"{}\": the given initial state has {} and {} entries; the model has {} DOFs",
          study.title, t.q0.size(), t.v0.size(), n));
    for (Index d = 0; d < n; ++d)
      if (t.q0[d] != 0.0 || t.v0[d] != 0.0) moving.push_back(d);
  }
  // A released blade moves its disk from the start: every phase integrates the same DOFs.
  std::vector<BladeRelease> releases = study.blade_releases;
  std::stable_sort(releases.begin(), releases.end(),
                   [](const BladeRelease& a, const BladeRelease& b) { return a.time < b.time; });
  for (const BladeRelease& r : releases) {
    if (r.node < 0 || r.node >= static_cast<Index>(out.model->nodes().size()))
      throw ModelError(
          fmt::format("study \"{}\": a blade release at node position {}, outside "
                      "the model",
                      study.title, r.node));
    if (!(r.time >= 0))
      throw ModelError(fmt::format("study \"{}\": a blade release at t = {} s (expected >= 0)",
                                   study.title, r.time));
    for (Dof d : {Dof::Ux, Dof::Uy, Dof::Rz}) moving.push_back(global_dof(r.node, d));
  }
  std::optional<FreeSpin> free_spin;
  if (study.free_spin) {
    if (study.speed.kind() != SpeedProfile::Kind::Constant)
      throw ModelError(fmt::format(
          "study \"{}\": a free speed starts from a constant profile's speed (its Ω(0)), not "
          "from a spin-down or a table",
          study.title));
    free_spin = FreeSpin{study.speed.speed(0.0), *study.free_spin, std::nullopt};
    // The spool is the reference spool's torsion through its first released or unbalanced node,
    // else its first interaction's node: checked here to name the node by its id.
    std::vector<Index> candidates;
    for (const BladeRelease& r : releases) candidates.push_back(r.node);
    for (const Unbalance& u : study.loads.unbalances) candidates.push_back(u.node);
    for (const auto& e : out.interactions) candidates.push_back(e->dofs().front() / kDofsPerNode);
    const auto on_reference = [&](Index n) {
      return out.model->node_spools()[static_cast<std::size_t>(n)] == 0;
    };
    const auto first = std::find_if(candidates.begin(), candidates.end(), on_reference);
    if (first == candidates.end() && !candidates.empty())
      throw ModelError(fmt::format(
          "study \"{}\": a free speed is the reference spool's (\"{}\"), and no unbalance, "
          "released blade or interaction is on it to find its torsion by",
          study.title, out.model->spools().front().name));
    const Index node = first != candidates.end() ? *first : 0;
    free_spin->spool_node = node;  // the same spool before and after a blade release
    spool_torsion_dofs(*out.linear, node, out.model.get());  // errors by node id
  }
  // The library's one composition of a transient: a RotorTransientSystem over the moving DOFs.
  out.transient = std::make_shared<const RotorTransientSystem>(
      out.linear, study.speed, study.loads, out.interactions, moving, free_spin, study.held_spools);
  // After each release: the disk without the blade, and the unbalance of the rest of it.
  std::shared_ptr<const RotorModel> model = out.model;
  LoadSet loads = study.loads;
  const UnitNames u = unit_names(out.model->units());
  for (const BladeRelease& r : releases) {
    model = std::make_shared<const RotorModel>(release_blade(*model, r));
    loads.unbalances.push_back(r.unbalance());
    auto system = std::make_shared<const RotorTransientSystem>(
        std::make_shared<const LinearRotorSystem>(
            build_linear_system(*model, {study.spin_acceleration_form})),
        study.speed, loads, out.interactions, moving, free_spin, study.held_spools);
    out.changes.push_back(
        {r.time, model, std::move(system),
         fmt::format("a blade of {:g} {} released from the disk at node {} (radius {:g} {}, angle "
                     "{:g} deg): an unbalance of {:g} {} from then on",
                     r.mass, u.mass, model->nodes()[static_cast<std::size_t>(r.node)].id, r.radius,
                     u.length, r.angle * 180.0 / std::numbers::pi, r.unbalance().amount,
                     model->units() == UnitSystem::InLbfS ? "lbf*s^2" : "kg*m")});
  }
  return out;
}

TransientResult run(const StudySystem& system, const TransientSettings& settings,
                    const RunControl& control) {
  check_settings(settings, fmt::format("model \"{}\"", system.model->name()));
  if (!control.cancel)
    return run_transient(*system.model, *system.transient, settings, control.progress,
                         control.all_dofs, system.changes);
  const auto progress = [&control](double t) {
    if (control.cancel->load(std::memory_order_relaxed)) return false;
    return !control.progress || control.progress(t);
  };
  return run_transient(*system.model, *system.transient, settings, progress, control.all_dofs,
                       system.changes);
}

TransientResult run(const Study& study, const RunControl& control) {
  return run(build(study), study.transient, control);
}

}  // namespace rubdyn
