// A study: everything a transient (blade-out) run needs, as plain values that a program can build
// or edit and that the TOML reader produces: the model, the study's damping, the speed profile,
// the loads, the interaction elements as specifications (parameters and node ids, not built
// elements) and the transient settings. Nothing here reads files; run.hpp turns a Study into
// the systems it describes and runs it.
#pragma once

#include <memory>
#include <optional>
#include <string>
#include <variant>
#include <vector>

#include "rubdyn/analysis/transient_analysis.hpp"
#include "rubdyn/core/units.hpp"
#include "rubdyn/interaction/bladed_disk.hpp"
#include "rubdyn/interaction/force_element.hpp"
#include "rubdyn/interaction/gap_element.hpp"
#include "rubdyn/interaction/gap_ring.hpp"
#include "rubdyn/interaction/nonlinear_spring.hpp"
#include "rubdyn/interaction/radial_gap.hpp"
#include "rubdyn/interaction/squeeze_film_damper.hpp"
#include "rubdyn/model/blade_release.hpp"
#include "rubdyn/model/damping_spec.hpp"
#include "rubdyn/model/loads.hpp"
#include "rubdyn/model/rotor_model.hpp"
#include "rubdyn/model/speed_profile.hpp"
#include "rubdyn/model/spool_torques.hpp"

namespace rubdyn {

/// One interaction element of a study: which model, its parameters (in the model's units) and
/// where it acts, by the user's node ids.
struct InteractionSpec {
  using Parameters =
      std::variant<RadialGapParameters, GapRingParameters, BladedDiskParameters,
                   NonlinearSpringParameters, SqueezeFilmDamperParameters, GapElementParameters>;
  /// Letters, digits, '_' and '-' (it names CSV columns and HDF5 groups); unique in a study.
  std::string name;
  int node = 0;                  ///< the rotor node id the element acts on
  std::optional<int> case_node;  ///< a casing node id (default: ground, a rigid casing)
  Parameters parameters;
  /// A flexible casing ring's node ids, in any order around the rotor axis (casing_ring.hpp):
  /// the contact meets the ring's chords and loads its nodes. Excludes case_node; radial gap,
  /// gap ring and bladed disk only.
  std::vector<int> casing_ring = {};
};

/// The element type's name as in study files: "radial_gap", "gap_ring", "bladed_disk",
/// "nonlinear_spring", "squeeze_film_damper" or "gap_element".
std::string_view interaction_type(const InteractionSpec::Parameters& parameters);

struct Study {
  std::string path;   ///< the file it was read from (empty for a study built in code)
  std::string title;  ///< names the run in outputs and pictures
  /// The rotor as modelled, with its own damping. Shared and immutable: editing a study in code
  /// means giving it another model, which leaves every copy of the study that shares this one
  /// unchanged.
  std::shared_ptr<const RotorModel> model;
  /// The study's damping model; replaces the model's own when given.
  std::optional<DampingSpec> damping;
  SpeedProfile speed = SpeedProfile::constant(0.0);
  /// Given: the speed is free, starting at speed.speed(0) (a constant profile), and follows from
  /// these torques on the spool (theory.md §2.10).
  std::optional<SpoolTorques> free_spin;
  /// Spools held at a constant speed of their own in the transient (the others turn at their
  /// speed ratio of the reference's profile or free speed; model/spool.hpp).
  std::vector<HeldSpool> held_spools;
  /// The unit the speed was given in: the transient pictures' speed axes follow it.
  SpeedUnit speed_unit = SpeedUnit::Rpm;
  /// How the torque that changes the spin acts, which sets the Ω̇ q term (theory.md §2.3).
  SpinAccelerationForm spin_acceleration_form = SpinAccelerationForm::FixedAxis;
  LoadSet loads;  ///< unbalances, nodal loads, gravity (node positions, as RotorModel::node_index)
  /// Blades released during the run (node positions), in any order.
  std::vector<BladeRelease> blade_releases;
  std::vector<InteractionSpec> interactions;
  /// Duration, scheme, step control, initial state and what to record (probe node positions;
  /// empty probes means the unbalanced nodes).
  TransientSettings transient;
  /// Supports and interactions (by name) whose loads on the structure `rubdyn run` writes as
  /// NASTRAN bulk data, interface_loads.bdf (io/interface_loads.hpp); the first id of its cards.
  std::vector<std::string> interface_loads;
  int interface_loads_first_id = 1000;
  /// Deflate level of transient.h5 ([output] compression): 0 stores the data as it is (the
  /// default: the fastest to write), 1-9 shuffle + deflate, smaller and slower.
  int hdf5_compression = 0;
  /// A NASTRAN deck's import notes (cards ignored or read by a convention), one line each.
  std::vector<std::string> model_notes = {};
};

/// The model the study runs: its model with the study's damping, if the study gives one.
/// Throws ModelError if the study has no model.
std::shared_ptr<const RotorModel> effective_model(const Study& study);

/// Builds one interaction element on `model` (node ids looked up there). Throws ModelError naming
/// the interaction when a node is missing or a parameter is out of range.
std::shared_ptr<const ForceElement> build_interaction(const InteractionSpec& spec,
                                                      const RotorModel& model);

/// Every interaction of the study, in order; names must be unique (else ModelError).
std::vector<std::shared_ptr<const ForceElement>> build_interactions(const Study& study,
                                                                    const RotorModel& model);

/// The interaction named `name`; throws ModelError if the study has none of that name.
InteractionSpec& interaction(Study& study, std::string_view name);
const InteractionSpec& interaction(const Study& study, std::string_view name);

/// (The error of interaction_parameters, out of line.)
[[noreturn]] void throw_wrong_interaction_type(const InteractionSpec& spec, std::string_view name);

/// The parameters of interaction `name` as type P (e.g. BladedDiskParameters); throws ModelError
/// if there is no such interaction or it is of another type.
template <class P>
P& interaction_parameters(Study& study, std::string_view name) {
  InteractionSpec& spec = interaction(study, name);
  if (P* p = std::get_if<P>(&spec.parameters)) return *p;
  throw_wrong_interaction_type(spec, name);
}
template <class P>
const P& interaction_parameters(const Study& study, std::string_view name) {
  const InteractionSpec& spec = interaction(study, name);
  if (const P* p = std::get_if<P>(&spec.parameters)) return *p;
  throw_wrong_interaction_type(spec, name);
}

}  // namespace rubdyn
