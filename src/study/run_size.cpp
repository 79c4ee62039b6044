#include "rubdyn/study/run_size.hpp"

#include <algorithm>
#include <cmath>
#include <set>

#include "rubdyn/core/error.hpp"

namespace rubdyn {
namespace {

// Bytes per entry of the elements' matrices ((6 · nodes)² an element, summed) while a run holds
// M, K, C, G and the other assembled matrices, the linear system's copies, the step's matrix
// and its sparse LU factors: 64 measured (the peak resident memory of 10-step runs of plain
// shafts of 2·10⁴ and 10⁵ nodes, 209 MB and 919 MB), taken as 80 for margin.
constexpr double kBytesPerElementEntry = 80.0;
// Vectors of the model's size: the state (q, v, a) and its previous copy, the Newton residual,
// step and forces, the expanded state the histories are read from.
constexpr double kStateVectors = 40.0;

}  // namespace

double estimate_system_bytes(const RotorModel& model) {
  double entries = 0;
  for (const auto& element : model.elements()) {
    const double dofs = static_cast<double>(kDofsPerNode * element->nodes().size());
    entries += dofs * dofs;  // an upper bound: shared nodes' entries are added once
  }
  return kBytesPerElementEntry * entries +
         kStateVectors * 8.0 * static_cast<double>(model.dof_count());
}

RunSizeEstimate estimate_run_size(const Study& study, bool all_dofs_streamed) {
  if (!study.model) throw ModelError("the study has no model");
  const RotorModel& model = *study.model;
  const TransientSettings& t = study.transient;
  RunSizeEstimate e;
  e.recorded_times =
      std::ceil(t.duration / t.control.time_step / std::max(1, t.record_every)) + 1.0;
  std::set<Index> probes(t.probe_nodes.begin(), t.probe_nodes.end());
  if (probes.empty())  // the unbalanced nodes
    for (const auto& u : study.loads.unbalances) probes.insert(u.node);
  double supports = 0;
  for (const auto& element : model.elements()) supports += element->transmits_support_load();
  // Per recorded time: time, speed, angle; per probe displacement and velocity (2 × 6); per
  // support its load (6); per interaction its load (6), contacts, penetration, power, work and
  // gyroscopic moment (2).
  const double probe_values = 12.0 * static_cast<double>(probes.size()),
               support_values = 6.0 * supports,
               interaction_values = 12.0 * static_cast<double>(study.interactions.size());
  // A free spin: Ω̇, 6 torques, 6 works and the kinetic energy; the energy budget's 12 columns.
  const double spin_values = study.free_spin ? 26.0 : 0.0;
  e.values_per_time = 3.0 + probe_values + support_values + interaction_values + spin_values;
  e.all_dofs_per_time = t.record_all_dofs ? static_cast<double>(model.dof_count()) : 0.0;
  const double in_memory = e.values_per_time + (all_dofs_streamed ? 0.0 : e.all_dofs_per_time);
  e.history_bytes = e.recorded_times * in_memory * 8.0 * 3.0;
  e.system_bytes = estimate_system_bytes(model);
  // probes.csv: time, speed and 7 columns a probe (the 6 DOFs and the radial displacement);
  // supports.csv: time and 6 a support; interactions.csv: time and 13 an interaction.
  const double csv_values =
      2.0 + 7.0 / 12.0 * probe_values + 1.0 + support_values +
      (study.interactions.empty() ? 0.0 : 1.0 + 13.0 / 12.0 * interaction_values) +
      (study.free_spin ? 5.0 + spin_values : 0.0);  // spin.csv: time, speed twice, angle;
                                                    // energy.csv: time
  e.output_bytes =
      e.recorded_times * (17.0 * csv_values + 8.0 * e.values_per_time + 8.0 * e.all_dofs_per_time);
  return e;
}

}  // namespace rubdyn
