#include "rubdyn/analysis/rotor_transient_system.hpp"

#include <algorithm>
#include <cmath>
#include <memory>
#include <vector>

#include <fmt/format.h>
#include <Eigen/Cholesky>

#include "rubdyn/analysis/static_analysis.hpp"
#include "rubdyn/core/error.hpp"
#include "rubdyn/solvers/dof_partition.hpp"

namespace rubdyn {

namespace {

// The last evaluation of a force element on this thread, inputs with output. A force element
// is a pure function of its inputs, so a monitor that asks again for the state the integrator
// has just converged on (the last one it evaluated) gets the same contribution without the
// work: a third of a plowing step's force evaluations. The element is named by ownership (a
// weak_ptr), so one built later at the same address is never taken for it.
struct LastEvaluation {
  std::weak_ptr<const ForceElement> element;
  KinematicState state;
  Vector q, qdot;
  ForceContribution out;
  bool valid = false;

  bool holds(const KinematicState& s, const Vector& ql, const Vector& vl) const {
    return valid && s.time == state.time && s.angle == state.angle && s.speed == state.speed &&
           s.acceleration == state.acceleration && ql == q && vl == qdot;
  }
};

// A few systems' elements at a time (a sweep's thread goes from case to case): past this many
// entries, an expired one or the oldest is taken.
constexpr std::size_t kLastEvaluationsKept = 32;

LastEvaluation& last_evaluation_of(const std::shared_ptr<const ForceElement>& element) {
  thread_local std::vector<LastEvaluation> kept;
  thread_local std::size_t next_replaced = 0;
  const auto same = [&](const LastEvaluation& e) {
    return !e.element.owner_before(element) && !element.owner_before(e.element);
  };
  if (auto it = std::find_if(kept.begin(), kept.end(), same); it != kept.end()) return *it;
  auto slot = std::find_if(kept.begin(), kept.end(),
                           [](const LastEvaluation& e) { return e.element.expired(); });
  if (slot == kept.end() && kept.size() < kLastEvaluationsKept)
    slot = kept.insert(kept.end(), LastEvaluation{});
  if (slot == kept.end())
    slot = kept.begin() + static_cast<std::ptrdiff_t>(next_replaced++ % kept.size());
  slot->element = element;
  slot->valid = false;
  return *slot;
}

}  // namespace

RotorTransientSystem::RotorTransientSystem(const LinearRotorSystem& linear, SpeedProfile speed,
                                           LoadSet loads,
                                           std::vector<std::shared_ptr<const ForceElement>> forces,
                                           const std::vector<Index>& moving,
                                           std::optional<FreeSpin> free_spin,
                                           std::vector<HeldSpool> held)
    : RotorTransientSystem(std::make_shared<const LinearRotorSystem>(linear), std::move(speed),
                           std::move(loads), std::move(forces), moving, std::move(free_spin),
                           std::move(held)) {}

RotorTransientSystem::RotorTransientSystem(std::shared_ptr<const LinearRotorSystem> linear,
                                           SpeedProfile speed, LoadSet loads,
                                           std::vector<std::shared_ptr<const ForceElement>> forces,
                                           const std::vector<Index>& moving,
                                           std::optional<FreeSpin> free_spin,
                                           std::vector<HeldSpool> held)
    : linear_(std::move(linear)),
      speed_(free_spin ? SpeedProfile::constant(free_spin->initial_speed) : std::move(speed)),
      loads_(std::move(loads)),
      forces_(std::move(forces)) {
  if (!linear_) throw ModelError("a transient system needs a linear system (got none)");
  const Index n = linear_->size();
  const auto check = [n](Index dof, std::string_view what) {
    if (dof < 0 || dof >= n)
      throw ModelError(fmt::format("{} acts on DOF {}, outside the model's {} DOFs", what, dof, n));
  };
  for (const NodalLoad& l : loads_.constant) check(l.dof, "a nodal load");
  for (const Unbalance& u : loads_.unbalances) check(global_dof(u.node, Dof::Uy), "an unbalance");
  for (const auto& e : forces_) {
    if (!e) throw ModelError("a transient system was given a null force element");
    for (Index d : e->dofs()) check(d, fmt::format("force element \"{}\"", e->name()));
  }
  for (Index d : moving) check(d, "a moving DOF");
  // Each load turns with its node's spool: at Ω_s = r Ω, ψ_s = r ψ, or held at its own speed
  // (model/spool.hpp, theory.md §2.12).
  const std::vector<SpoolMotion> motions = spool_motions(held);
  const auto motion_of_node = [&](Index node) -> const SpoolMotion* {
    if (linear_->node_spools.empty()) return &motions.front();
    const int spool = linear_->node_spools.at(static_cast<std::size_t>(node));
    return spool == kNoSpool ? nullptr : &motions[static_cast<std::size_t>(spool)];
  };
  for (const Unbalance& u : loads_.unbalances) {
    const SpoolMotion* motion = motion_of_node(u.node);
    if (motion == nullptr)
      throw ModelError(fmt::format(
          "an unbalance at node position {} is on no spool: a node that does not turn carries no "
          "unbalance",
          u.node));
    unbalance_motion_.push_back(*motion);
  }
  for (const auto& e : forces_) {
    const SpoolMotion* motion = motion_of_node(e->dofs().front() / kDofsPerNode);
    const SpoolMotion still{0.0, std::nullopt};  // a node that does not turn: no spin
    if (motion != nullptr && motion->ratio < 0)
      throw ModelError(fmt::format(
          "interaction \"{}\" is on a spool that turns against the reference (speed ratio {}): "
          "its friction and plowing laws take a positive spin; make that spool the reference",
          e->name(), motion->ratio));
    force_motion_.push_back(motion != nullptr ? *motion : still);
  }
  if (free_spin) {
    // The free speed is the reference spool's: another spool turning at a ratio of it would be
    // geared to it; held at its own speed, it is not.
    for (std::size_t s = 1; s < motions.size(); ++s)
      if (!motions[s].held_speed)
        throw ModelError(fmt::format(
            "a free spin is the reference spool's (\"{}\"); spool \"{}\" would turn at a fixed "
            "ratio of it, geared to it: hold it at a speed of its own, or give the speed as a "
            "profile",
            linear_->spools[0].name, linear_->spools[s].name));
  }
  Vector constant = Vector::Zero(n);
  std::vector<Index> mark_later;
  if (!loads_.gravity.isZero(0.0)) constant += gravity_load(*linear_, loads_.gravity);
  for (const NodalLoad& l : loads_.constant) {
    if (l.history) {
      mark_later.push_back(l.dof);  // a load that starts at 0 still moves its block
      continue;
    }
    constant[l.dof] += l.value;
  }

  // Which independent blocks move: those holding a loaded DOF, an unbalance, a force element's
  // DOF or a given moving DOF; a force element spanning several blocks moves them all.
  std::vector<Index> block_of(static_cast<std::size_t>(n), -1);
  for (std::size_t b = 0; b < linear_->blocks.size(); ++b)
    for (Index d : linear_->blocks[b])
      block_of[static_cast<std::size_t>(d)] = static_cast<Index>(b);
  std::vector<bool> moves(linear_->blocks.size(), false);
  const std::vector<Index> eliminated = linear_->eliminated_dofs();
  const auto fixed = [&](Index dof) {  // fixed, or a rigid link's dependent DOF
    return std::binary_search(eliminated.begin(), eliminated.end(), dof);
  };
  auto mark = [&](Index dof) {
    if (fixed(dof))  // a load there goes straight into the constraint: it moves nothing
      throw ModelError(fmt::format(
          "DOF {} (node position {}, rotor-frame {}) is fixed or follows a rigid link: a "
          "time-varying load, "
          "an unbalance or an interaction there is not taken (put it on the independent node)",
          dof, dof / kDofsPerNode, dof_name(static_cast<Dof>(dof % kDofsPerNode))));
    const Index b = block_of[static_cast<std::size_t>(dof)];
    if (b >= 0) moves[static_cast<std::size_t>(b)] = true;
  };
  // A constant load on a rigid link's dependent DOF acts through the link (Pᵀ f); on a fixed
  // DOF it is an error, gravity's excepted (its reaction).
  for (const NodalLoad& l : loads_.constant)
    if (l.history ||
        std::binary_search(linear_->fixed_dofs.begin(), linear_->fixed_dofs.end(), l.dof))
      mark(l.dof);
  constant = linear_->to_independent(constant);
  for (Index d = 0; d < n; ++d)
    if (constant[d] != 0.0 && !fixed(d)) mark(d);
  for (const Unbalance& u : loads_.unbalances) {
    mark(global_dof(u.node, Dof::Ux));
    mark(global_dof(u.node, Dof::Uy));
  }
  for (const auto& e : forces_)
    for (Index d : e->dofs()) mark(d);
  for (Index d : moving) mark(d);
  for (Index d : mark_later) mark(d);
  if (linear_->blocks.empty()) moves.clear();
  local_.assign(static_cast<std::size_t>(n), -1);
  for (Index d = 0; d < n; ++d) {
    const Index b = block_of[static_cast<std::size_t>(d)];
    if ((b < 0 && !fixed(d)) || (b >= 0 && moves[static_cast<std::size_t>(b)])) {
      local_[static_cast<std::size_t>(d)] = static_cast<Index>(active_.size());
      active_.push_back(d);
    }
  }
  mass_ = extract_block(linear_->mass, active_);
  damping_ = extract_block(linear_->damping, active_);
  gyroscopic_ = extract_block(linear_->gyroscopic, active_);
  stiffness_ = extract_block(linear_->stiffness, active_);
  spin_acceleration_ = extract_block(linear_->spin_acceleration, active_);
  for (const auto& e : forces_) {
    std::vector<Index> local;
    for (Index d : e->dofs()) local.push_back(local_index(d));
    const Index first = size();  // an element's own DOFs follow those before it
    own_dof_position_.push_back(e->own_dof_count() > 0 ? first : -1);
    for (Index i = 0; i < e->own_dof_count(); ++i) local.push_back(first + i);
    own_dof_count_ += e->own_dof_count();
    force_dofs_.push_back(std::move(local));
  }
  add_own_dofs();
  hold_spools(motions);
  constant_ = restrict(constant);
  // A speed table on a block at rest exerts nothing (q = 0 there); its DOFs share one block.
  for (const auto& support : linear_->speed_dependent_supports) {
    SpeedTerm term;
    term.table = support.table;
    std::vector<Index> global;
    for (Index d : support.dofs)
      if (local_index(d) >= 0) {
        global.push_back(d);
        term.dofs.push_back(local_index(d));
      }
    if (global.empty()) continue;
    for (std::size_t i = 0; i < support.stiffness.size(); ++i) {
      term.stiffness.push_back(Matrix(extract_block(support.stiffness[i], global)));
      term.damping.push_back(Matrix(extract_block(support.damping[i], global)));
    }
    speed_terms_.push_back(std::move(term));
  }
  if (free_spin) {
    // The spool's torsion is found through a node of the reference spool: the given one, else
    // the first unbalanced or interaction node on it.
    const auto on_reference = [&](Index node) {
      return linear_->node_spools.empty() ||
             linear_->node_spools.at(static_cast<std::size_t>(node)) == 0;
    };
    std::vector<Index> candidates;
    for (const Unbalance& u : loads_.unbalances) candidates.push_back(u.node);
    for (const auto& e : forces_) candidates.push_back(e->dofs().front() / kDofsPerNode);
    const auto first = std::find_if(candidates.begin(), candidates.end(), on_reference);
    const Index node = free_spin->spool_node       ? static_cast<Index>(*free_spin->spool_node)
                       : first != candidates.end() ? *first
                                                   : 0;
    if (node < 0 || node >= n / kDofsPerNode)
      throw ModelError(fmt::format("the free spool's node position {} is outside the model", node));
    if (!on_reference(node))
      throw ModelError(fmt::format(
          "a free spin is the reference spool's (\"{}\"): its node position {} is on another",
          linear_->spools[0].name, node));
    std::vector<Index> spool = spool_torsion_dofs(*linear_, node);
    // A torsional link to another spool would give the free spool that spool's inertia.
    for (Index d : spool)
      if (!on_reference(d / kDofsPerNode))
        throw ModelError(fmt::format(
            "the free spool's torsion reaches node position {}, which is not on the reference "
            "spool "
            "\"{}\": an intershaft link in torsion (krz, crz) would gear the spools together",
            d / kDofsPerNode, linear_->spools[0].name));
    std::vector<Index> spool_local;
    for (Index d : spool) spool_local.push_back(local_index(d));
    // Only the free spool's unbalances react on its spin (a held spool's drive holds its own).
    std::vector<Unbalance> spool_unbalances;
    std::vector<std::pair<Index, Index>> unbalance_local;
    for (std::size_t i = 0; i < loads_.unbalances.size(); ++i) {
      if (unbalance_motion_[i].held_speed) continue;
      const Unbalance& u = loads_.unbalances[i];
      spool_unbalances.push_back(u);
      unbalance_local.emplace_back(local_index(global_dof(u.node, Dof::Ux)),
                                   local_index(global_dof(u.node, Dof::Uy)));
    }
    spool_ = std::make_shared<FreeSpool>(*linear_, std::move(spool), std::move(spool_local),
                                         std::move(spool_unbalances), std::move(unbalance_local),
                                         std::move(*free_spin));
    spool_->set_coupling_matrices(gyroscopic_, spin_acceleration_);
  }
  bool stateful = false;
  force_states_ = std::make_shared<ForceStates>();
  for (const auto& e : forces_) {
    force_states_->accepted.push_back(e->initial_state());
    stateful = stateful || e->state_size() > 0;
  }
  force_states_->trial = force_states_->previous = force_states_->accepted;
  if (stateful) make_stepper();
}

// Advances the force elements' states beside the step (the element's own rule from the accepted
// state to the trial's end, force_element.hpp) and forwards the step to the free spool. The
// forces over a trial step read the accepted states, so a trial's state moves nothing the
// Newton iteration reads.
class RotorTransientSystem::ForceStateStepper final : public CoupledState {
 public:
  explicit ForceStateStepper(const RotorTransientSystem& system) : system_(system) {}
  void predict(double t0, double t1) override {
    if (system_.spool_) system_.spool_->predict(t0, t1);
  }
  double update(double t0, double t1, const Vector& q1, const Vector& v1, const Vector& a1,
                Vector& g1, const NonlinearTangent* tangent, CouplingBorder* border) override {
    const double change =
        system_.spool_ ? system_.spool_->update(t0, t1, q1, v1, a1, g1, tangent, border) : 0.0;
    ForceStates& states = *system_.force_states_;
    const KinematicState reference = system_.kinematics(t1);
    for (std::size_t k = 0; k < system_.forces_.size(); ++k) {
      const ForceElement& e = *system_.forces_[k];
      if (e.state_size() == 0) continue;
      const auto& dofs = system_.force_dofs_[k];
      const auto n = static_cast<Index>(dofs.size());
      q_.resize(n);
      v_.resize(n);
      for (Index i = 0; i < n; ++i) {
        q_[i] = q1[dofs[i]];
        v_[i] = v1[dofs[i]];
      }
      e.advance_state(system_.force_motion_[k].at(reference), q_, v_, t1 - t0, states.accepted[k],
                      states.trial[k]);
    }
    return change;
  }
  void settle(double t, const Vector& q, const Vector& v, const Vector& a, Vector& g) override {
    if (system_.spool_) system_.spool_->settle(t, q, v, a, g);
  }
  void accept(double t1) override {
    if (system_.spool_) system_.spool_->accept(t1);
    ForceStates& states = *system_.force_states_;
    for (std::size_t k = 0; k < states.accepted.size(); ++k)
      if (states.accepted[k].size() > 0) {
        states.previous[k].swap(states.accepted[k]);
        states.accepted[k] = states.trial[k];
      }
  }

 private:
  const RotorTransientSystem& system_;
  Vector q_, v_;
};

void RotorTransientSystem::make_stepper() { stepper_ = std::make_shared<ForceStateStepper>(*this); }

CoupledState* RotorTransientSystem::coupled_state() const {
  if (stepper_) return stepper_.get();
  return spool_.get();
}

void RotorTransientSystem::reset_force_states() const {
  for (std::size_t k = 0; k < forces_.size(); ++k)
    force_states_->accepted[k] = force_states_->trial[k] = force_states_->previous[k] =
        forces_[k]->initial_state();
}

void RotorTransientSystem::continue_force_states(const RotorTransientSystem& from) const {
  if (from.force_states_ == force_states_) return;  // the same states already
  for (std::size_t k = 0; k < forces_.size(); ++k)
    for (std::size_t j = 0; j < from.forces_.size(); ++j)
      if (from.forces_[j] == forces_[k] && forces_[k]->state_size() > 0) {
        force_states_->accepted[k] = force_states_->trial[k] = force_states_->previous[k] =
            from.force_states_->accepted[j];
      }
}

const Vector& RotorTransientSystem::force_state(std::size_t k) const {
  if (k >= forces_.size())
    throw ModelError(fmt::format("force element {} of {}: no such element", k, forces_.size()));
  return force_states_->accepted[k];
}

namespace {

// Always checked: vectors may come from a binding, and a wrong size must not read past the end.
[[noreturn, gnu::cold, gnu::noinline]] void wrong_size(Index size, Index n, const char* what) {
  throw ModelError(fmt::format("{}: expected a vector of {} entries, got {}", what, n, size));
}

// Inline and cheap on the hot path (every Newton iteration); the message is built out of line.
inline void require_size(const Vector& v, Index n, const char* what) {
  if (v.size() != n) [[unlikely]]
    wrong_size(v.size(), n, what);
}

}  // namespace

KinematicState RotorTransientSystem::SpoolMotion::at(const KinematicState& reference) const {
  if (held_speed) return {reference.time, *held_speed * reference.time, *held_speed, 0.0};
  if (ratio == 1.0) return reference;
  return {reference.time, ratio * reference.angle, ratio * reference.speed,
          ratio * reference.acceleration};
}

std::vector<RotorTransientSystem::SpoolMotion> RotorTransientSystem::spool_motions(
    const std::vector<HeldSpool>& held) const {
  std::vector<SpoolMotion> motions;
  for (const Spool& s : linear_->spools) motions.push_back({s.speed_ratio, std::nullopt});
  if (motions.empty()) motions.push_back({1.0, std::nullopt});  // a system built by hand
  for (const HeldSpool& h : held) {
    if (h.spool <= 0 || h.spool >= static_cast<int>(motions.size()))
      throw ModelError(fmt::format(
          "a held spool must be one of the model's spools other than the reference (1 to {}), "
          "got {}",
          motions.size() - 1, h.spool));
    SpoolMotion& m = motions[static_cast<std::size_t>(h.spool)];
    if (m.held_speed)
      throw ModelError(fmt::format("spool \"{}\" is held twice",
                                   linear_->spools[static_cast<std::size_t>(h.spool)].name));
    if (!(h.speed >= 0) || !std::isfinite(h.speed))
      throw ModelError(fmt::format("spool \"{}\": a held speed must be finite and >= 0, got {}",
                                   linear_->spools[static_cast<std::size_t>(h.spool)].name,
                                   h.speed));
    m.held_speed = m.ratio < 0 ? -h.speed : h.speed;  // the spool's own sense of rotation
  }
  return motions;
}

void RotorTransientSystem::hold_spools(const std::vector<SpoolMotion>& motions) {
  holds_spools_ = std::any_of(motions.begin(), motions.end(),
                              [](const SpoolMotion& m) { return m.held_speed.has_value(); });
  if (!holds_spools_) return;
  // G holds r_s G_s on each spool's DOFs (an element's entries never mix spools): a held
  // spool's rows leave the speed-varying term and enter the damping as Ω_s G_s; its Ω̇ term
  // vanishes with Ω̇_s = 0.
  const auto factor = [&](Index row) -> std::optional<double> {
    const int spool = linear_->node_spools.at(
        static_cast<std::size_t>(active_[static_cast<std::size_t>(row)] / kDofsPerNode));
    if (spool == kNoSpool) return std::nullopt;
    const SpoolMotion& m = motions[static_cast<std::size_t>(spool)];
    if (!m.held_speed) return std::nullopt;
    return *m.held_speed / m.ratio;
  };
  std::vector<Eigen::Triplet<double>> varying, damping, stiffness;
  for (Index c = 0; c < gyroscopic_.outerSize(); ++c)
    for (SparseMatrix::InnerIterator it(gyroscopic_, c); it; ++it) {
      if (const auto f = factor(it.row()))
        damping.emplace_back(it.row(), it.col(), *f * it.value());
      else
        varying.emplace_back(it.row(), it.col(), it.value());
    }
  for (Index c = 0; c < spin_acceleration_.outerSize(); ++c)
    for (SparseMatrix::InnerIterator it(spin_acceleration_, c); it; ++it)
      if (!factor(it.row())) stiffness.emplace_back(it.row(), it.col(), it.value());
  for (Index c = 0; c < damping_.outerSize(); ++c)
    for (SparseMatrix::InnerIterator it(damping_, c); it; ++it)
      damping.emplace_back(it.row(), it.col(), it.value());
  const Index n = size();
  const auto build = [n](const std::vector<Eigen::Triplet<double>>& t) {
    SparseMatrix m(n, n);
    m.setFromTriplets(t.begin(), t.end());
    m.makeCompressed();
    return m;
  };
  gyroscopic_ = build(varying);
  spin_acceleration_ = build(stiffness);
  damping_ = build(damping);
}

void RotorTransientSystem::add_own_dofs() {
  if (own_dof_count_ == 0) return;
  const Index n = size();
  std::vector<Eigen::Triplet<double>> mass;
  for (Index c = 0; c < mass_.outerSize(); ++c)
    for (SparseMatrix::InnerIterator it(mass_, c); it; ++it)
      mass.emplace_back(it.row(), it.col(), it.value());
  for (std::size_t k = 0; k < forces_.size(); ++k)
    for (const Eigen::Triplet<double>& t : forces_[k]->own_mass()) {
      const auto& dofs = force_dofs_[k];
      const auto i = static_cast<std::size_t>(t.row()), j = static_cast<std::size_t>(t.col());
      if (i >= dofs.size() || j >= dofs.size() || dofs[i] < 0 || dofs[j] < 0)
        throw ModelError(fmt::format("force element \"{}\": its own mass is outside its DOFs",
                                     forces_[k]->name()));
      mass.emplace_back(dofs[i], dofs[j], t.value());
    }
  mass_.resize(n, n);
  mass_.setFromTriplets(mass.begin(), mass.end());
  mass_.makeCompressed();
  // A blade's modal mass is part of its disk's: the disk must hold it. The mass on the DOFs an
  // element's own mass couples must stay positive definite.
  for (std::size_t k = 0; k < forces_.size(); ++k) {
    std::vector<Index> coupled;
    for (const Eigen::Triplet<double>& t : forces_[k]->own_mass())
      for (Index i : {t.row(), t.col()})
        coupled.push_back(force_dofs_[k][static_cast<std::size_t>(i)]);
    std::sort(coupled.begin(), coupled.end());
    coupled.erase(std::unique(coupled.begin(), coupled.end()), coupled.end());
    if (coupled.empty()) continue;
    const Matrix block(extract_block(mass_, coupled));
    if (Eigen::LLT<Matrix>(block).info() != Eigen::Success)
      throw ModelError(fmt::format(
          "force element \"{}\": the mass on its DOFs with its own (flexible blades' modal "
          "masses) is not positive definite: a blade's modal mass is part of its disk's, so the "
          "disk node's mass must exceed the sum of its blades' modal masses",
          forces_[k]->name()));
  }
  for (SparseMatrix* m : {&damping_, &gyroscopic_, &stiffness_, &spin_acceleration_})
    m->conservativeResize(n, n);
}

Vector RotorTransientSystem::expand(const Vector& active) const {
  require_size(active, size(), "RotorTransientSystem::expand (active DOFs)");
  Vector full = Vector::Zero(linear_->size());
  for (std::size_t i = 0; i < active_.size(); ++i) full[active_[i]] = active[static_cast<Index>(i)];
  return linear_->expand(full);  // a rigid link's dependent DOFs follow their node
}

Vector RotorTransientSystem::restrict(const Vector& full) const {
  require_size(full, full_size(), "RotorTransientSystem::restrict (all DOFs)");
  Vector out = Vector::Zero(size());
  for (std::size_t i = 0; i < active_.size(); ++i) out[static_cast<Index>(i)] = full[active_[i]];
  return out;
}

KinematicState RotorTransientSystem::kinematics(double t) const {
  if (spool_) return spool_->kinematics(t);
  return {t, speed_.angle(t), speed_.speed(t), speed_.acceleration(t)};
}

void RotorTransientSystem::external_force(double t, Vector& force) const {
  external_force(kinematics(t), force);
}

void RotorTransientSystem::add_load_histories(double t, Vector& force) const {
  for (const NodalLoad& l : loads_.constant)
    if (l.history) force[local_index(l.dof)] += (*l.history)(t);
}

Vector RotorTransientSystem::nodal_force(double t) const {
  Vector f = constant_;
  add_load_histories(t, f);
  return f;
}

void RotorTransientSystem::external_force(const KinematicState& k, Vector& force) const {
  force = constant_;
  add_varying_force(k, force);
}

std::vector<Index> RotorTransientSystem::varying_force_dofs() const {
  std::vector<Index> dofs;
  for (const NodalLoad& l : loads_.constant)
    if (l.history) dofs.push_back(local_index(l.dof));
  for (const Unbalance& u : loads_.unbalances)
    for (Dof d : {Dof::Ux, Dof::Uy}) dofs.push_back(local_index(global_dof(u.node, d)));
  std::sort(dofs.begin(), dofs.end());
  dofs.erase(std::unique(dofs.begin(), dofs.end()), dofs.end());
  return dofs;
}

void RotorTransientSystem::add_varying_force(const KinematicState& k, Vector& force) const {
  add_load_histories(k.time, force);
  if (loads_.unbalances.empty()) return;
  const double t = k.time;
  for (std::size_t i = 0; i < loads_.unbalances.size(); ++i) {
    const Unbalance& u = loads_.unbalances[i];
    const KinematicState spin = unbalance_motion_[i].at(k);
    const Eigen::Vector2d f = unbalance_force(u, t, spin.angle, spin.speed, spin.acceleration);
    force[local_index(global_dof(u.node, Dof::Ux))] += f[0];
    force[local_index(global_dof(u.node, Dof::Uy))] += f[1];
  }
}

void RotorTransientSystem::add_speed_terms(double speed, const Vector& q, const Vector& qdot,
                                           Vector& force, NonlinearTangent* tangent) const {
  thread_local Vector ql, vl, f;
  thread_local Matrix k, c;
  for (const SpeedTerm& term : speed_terms_) {
    const auto n = static_cast<Index>(term.dofs.size());
    const auto [i, w] = term.table.bracket(speed);
    k = (1 - w) * term.stiffness[i];
    c = (1 - w) * term.damping[i];
    if (w != 0) {
      k += w * term.stiffness[i + 1];
      c += w * term.damping[i + 1];
    }
    ql.resize(n);
    vl.resize(n);
    for (Index a = 0; a < n; ++a) {
      ql[a] = q[term.dofs[static_cast<std::size_t>(a)]];
      vl[a] = qdot[term.dofs[static_cast<std::size_t>(a)]];
    }
    f.noalias() = -(k * ql);
    f.noalias() -= c * vl;
    for (Index a = 0; a < n; ++a) force[term.dofs[static_cast<std::size_t>(a)]] += f[a];
    if (tangent == nullptr) continue;
    for (Index a = 0; a < n; ++a)
      for (Index b = 0; b < n; ++b) {
        const Index ga = term.dofs[static_cast<std::size_t>(a)],
                    gb = term.dofs[static_cast<std::size_t>(b)];
        if (k(a, b) != 0) tangent->d_q.emplace_back(ga, gb, -k(a, b));
        if (c(a, b) != 0) tangent->d_qdot.emplace_back(ga, gb, -c(a, b));
      }
  }
}

bool RotorTransientSystem::add_nonlinear_force(double t, const Vector& q, const Vector& qdot,
                                               Vector& force, NonlinearTangent* tangent) const {
  return add_forces(t, q, qdot, force, tangent, force_states_->accepted);
}

bool RotorTransientSystem::add_nonlinear_force_before_accept(double t, const Vector& q,
                                                             const Vector& qdot,
                                                             Vector& force) const {
  return add_forces(t, q, qdot, force, nullptr, force_states_->previous);
}

bool RotorTransientSystem::add_forces(double t, const Vector& q, const Vector& qdot, Vector& force,
                                      NonlinearTangent* tangent,
                                      const std::vector<Vector>& states) const {
  if (forces_.empty() && speed_terms_.empty()) return false;
  require_size(q, size(), "RotorTransientSystem: q");
  require_size(qdot, size(), "RotorTransientSystem: qdot");
  require_size(force, size(), "RotorTransientSystem: force");
  const KinematicState reference = kinematics(t);
  // The supports' speed tables follow the reference spool's speed.
  add_speed_terms(reference.speed, q, qdot, force, tangent);
  // Each element is evaluated into its thread's last evaluation (LastEvaluation): buffers kept
  // from call to call (new ones each time were five allocations a call, a tenth of a rubbing
  // step), one set per thread, so a system stays usable from several threads at once.
  bool any = !speed_terms_.empty();
  for (std::size_t k = 0; k < forces_.size(); ++k) {
    const auto& dofs = force_dofs_[k];
    const auto n = static_cast<Index>(dofs.size());
    LastEvaluation& last = last_evaluation_of(forces_[k]);
    last.valid = false;  // until evaluate() has returned
    last.q.resize(n);
    last.qdot.resize(n);
    for (Index i = 0; i < n; ++i) {
      last.q[i] = q[dofs[i]];
      last.qdot[i] = qdot[dofs[i]];
    }
    last.state = force_motion_[k].at(reference);
    const Vector& own = states[k];
    if (own.size() > 0) {
      forces_[k]->evaluate(last.state, last.q, last.qdot, own, last.out);
    } else {
      forces_[k]->evaluate(last.state, last.q, last.qdot, last.out);
      last.valid = true;  // a stateless element's output is a function of these inputs
    }
    const ForceContribution& c = last.out;
    if (!c.active) continue;
    any = true;
    const auto add_entries = [&](Index i, Index j) {
      if (c.d_force_d_q(i, j) != 0)
        tangent->d_q.emplace_back(dofs[i], dofs[j], c.d_force_d_q(i, j));
      if (c.d_force_d_qdot(i, j) != 0)
        tangent->d_qdot.emplace_back(dofs[i], dofs[j], c.d_force_d_qdot(i, j));
    };
    if (!c.touched.empty()) {  // zero outside its touched DOFs (force_element.hpp)
      for (Index i : c.touched) force[dofs[i]] += c.force[i];
      if (tangent == nullptr) continue;
      for (Index i : c.touched)
        for (Index j : c.touched) add_entries(i, j);
      continue;
    }
    for (Index i = 0; i < n; ++i) force[dofs[i]] += c.force[i];
    if (tangent == nullptr) continue;
    for (Index i = 0; i < n; ++i)
      for (Index j = 0; j < n; ++j) add_entries(i, j);
  }
  return any;
}

void RotorTransientSystem::evaluate_force(std::size_t k, double t, const Vector& q,
                                          const Vector& qdot, ForceContribution& out) const {
  if (k >= forces_.size())
    throw ModelError(fmt::format("force element {} of {}: no such element", k, forces_.size()));
  require_size(q, size(), "RotorTransientSystem::evaluate_force: q");
  require_size(qdot, size(), "RotorTransientSystem::evaluate_force: qdot");
  const auto& dofs = force_dofs_[k];
  const auto n = static_cast<Index>(dofs.size());
  thread_local Vector ql, vl;  // as in add_nonlinear_force: no allocation a step
  ql.resize(n);
  vl.resize(n);
  for (Index i = 0; i < n; ++i) {
    ql[i] = q[dofs[i]];
    vl[i] = qdot[dofs[i]];
  }
  const KinematicState state = force_motion_[k].at(kinematics(t));
  const Vector& own = force_states_->accepted[k];
  if (own.size() > 0) {
    forces_[k]->evaluate(state, ql, vl, own, out);
    return;
  }
  const LastEvaluation& last = last_evaluation_of(forces_[k]);
  if (last.holds(state, ql, vl))
    out = last.out;
  else
    forces_[k]->evaluate(state, ql, vl, out);
}

std::vector<std::pair<Index, Index>> RotorTransientSystem::nonlinear_pattern() const {
  std::vector<std::pair<Index, Index>> p;
  for (const auto& dofs : force_dofs_)
    for (Index i : dofs)
      for (Index j : dofs) p.emplace_back(i, j);
  for (const SpeedTerm& term : speed_terms_)
    for (Index i : term.dofs)
      for (Index j : term.dofs) p.emplace_back(i, j);
  return p;
}

std::shared_ptr<const RotorTransientSystem> RotorTransientSystem::with_force(
    std::shared_ptr<const ForceElement> element) const {
  if (!element) throw ModelError("a transient system was given a null force element");
  auto copy = std::make_shared<RotorTransientSystem>(*this);
  std::vector<Index> local;
  for (Index d : element->dofs()) {
    if (d < 0 || d >= full_size() || local_index(d) < 0)
      throw ModelError(fmt::format(
          "force element \"{}\" acts on DOF {}, which this transient does not integrate",
          element->name(), d));
    local.push_back(local_index(d));
  }
  copy->force_dofs_.push_back(std::move(local));
  copy->own_dof_position_.push_back(-1);
  copy->force_motion_.push_back(SpoolMotion{0.0, std::nullopt});  // it reads the time only
  if (element->state_size() > 0 || element->own_dof_count() > 0)
    throw ModelError(
        fmt::format("force element \"{}\" keeps a state or DOFs of its own: it cannot join a run",
                    element->name()));
  // The states go on from where the run is, in the copy's own; the new element has none.
  copy->force_states_ = std::make_shared<ForceStates>(*force_states_);
  copy->force_states_->accepted.emplace_back();
  copy->force_states_->trial.emplace_back();
  copy->force_states_->previous.emplace_back();
  copy->forces_.push_back(std::move(element));
  if (copy->stepper_) copy->make_stepper();
  return copy;
}

std::vector<double> RotorTransientSystem::breakpoints() const {
  std::vector<double> b = speed_.corners();
  for (const auto& e : forces_) {
    const std::vector<double> own = e->breakpoints();
    b.insert(b.end(), own.begin(), own.end());
  }
  for (const Unbalance& u : loads_.unbalances) b.push_back(u.onset);
  for (const NodalLoad& l : loads_.constant)
    if (l.history) b.insert(b.end(), l.history->knots().begin(), l.history->knots().end());
  if (spool_ && spool_->spin().torques.versus_time) {
    const auto& knots = spool_->spin().torques.versus_time->knots();
    b.insert(b.end(), knots.begin(), knots.end());
  }
  std::sort(b.begin(), b.end());
  b.erase(std::unique(b.begin(), b.end()), b.end());
  return b;
}

}  // namespace rubdyn
