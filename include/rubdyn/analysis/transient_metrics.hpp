// Scalar results of one transient run, for run summaries and parameter sweeps: the peaks of the
// probe displacements and of the interaction histories, the rub work, the share of contact points
// in contact, and the run's statistics. Pure functions of a TransientResult (and of the model,
// for node ids). Units are the model's consistent units (core/units.hpp); times in s.
#pragma once

#include <vector>

#include "rubdyn/analysis/transient_analysis.hpp"
#include "rubdyn/model/rotor_model.hpp"

namespace rubdyn {

/// Maximum radial displacement √(ux² + uy²) (length) of one probe over the recorded times and
/// when it occurred (s).
struct ProbePeak {
  int node_id = 0;
  double radial = 0, time = 0;
};
std::vector<ProbePeak> probe_peaks(const RotorModel& model, const TransientResult& result);

/// Peaks of one interaction's history over the recorded times.
struct InteractionPeaks {
  double max_in_plane_force = 0;  ///< largest √(fx² + fy²) of its load (force)
  double max_penetration = 0;     ///< length
  int max_contacts = 0;
  double share_of_rows_in_contact = 0;  ///< recorded rows with at least one contact / rows
  double rub_work = 0;                  ///< at the last recorded time (force·length)
};
InteractionPeaks interaction_peaks(const InteractionHistory& history);

/// The scalar metrics of one run.
struct TransientMetrics {
  double max_radial_displacement = 0;  ///< length: largest √(ux² + uy²) over probes and times
  int max_radial_node = 0;             ///< node id of the probe where it occurs (0: no probes)
  double time_of_max_radial = 0;       ///< s
  double max_contact_force = 0;        ///< force: largest in-plane force over the interactions
  double max_penetration = 0;          ///< length: largest over the interactions
  double rub_work = 0;                 ///< force·length: Σ of the interactions' final rub work
  /// Σ contacts / Σ contact points over the interactions, averaged over the recorded time span
  /// (trapezoid rule on the recorded times; the single value if there is one row); 0 if no
  /// interaction has contact points.
  double contact_share = 0;
  TransientResult::Status status = TransientResult::Status::Completed;
  double final_time = 0;  ///< s: the time reached
  long steps = 0;
  long newton_iterations = 0;
  double wall_time = 0;            ///< s (TransientResult::wall_time)
  double max_support_force = 0;    ///< force: largest √(fx² + fy²) over supports and times
  int max_support_force_node = 0;  ///< that support's first node id (0: no supports)
  double time_of_max_support_force = 0;  ///< s
  double max_support_axial_force = 0;    ///< force: largest |fz| over supports and times
  double max_support_moment = 0;  ///< moment: largest √(mx² + my²) over supports and times
};
TransientMetrics transient_metrics(const RotorModel& model, const TransientResult& result);

}  // namespace rubdyn
