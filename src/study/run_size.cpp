#include "rubdyn/study/run_size.hpp"

#include <algorithm>
#include <cmath>
#include <set>

#include "rubdyn/core/error.hpp"

namespace rubdyn {

RunSizeEstimate estimate_run_size(const Study& study) {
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
  // gyroscopic moment (2); all DOFs if asked.
  e.values_per_time = 3.0 + 12.0 * static_cast<double>(probes.size()) + 6.0 * supports +
                      12.0 * static_cast<double>(study.interactions.size()) +
                      (t.record_all_dofs ? static_cast<double>(model.dof_count()) : 0.0);
  e.history_bytes = e.recorded_times * e.values_per_time * 8.0 * 3.0;
  return e;
}

}  // namespace rubdyn
