// Parameter sweeps of a study: which numbers vary (by key path, key_path.hpp) over which cases
// (study/sweep_design.hpp: grids, zipped lists, ranges, Monte Carlo draws), how each case's study
// is made, and what each case's run yields (one record of scalar metrics). A sweep file is read
// into a SweepDefinition by io/sweep_reader.hpp; a program can build one in code and sweep a
// Study it holds with vary_study(). Running the cases: run_sweep() here (threads), or the
// command line (threads and MPI ranks, resumable).
#pragma once

#include <array>
#include <cstdint>
#include <functional>
#include <optional>
#include <string>
#include <string_view>
#include <vector>

#include "rubdyn/analysis/transient_metrics.hpp"
#include "rubdyn/core/error.hpp"
#include "rubdyn/core/units.hpp"
#include "rubdyn/study/study.hpp"
#include "rubdyn/study/sweep_design.hpp"

namespace rubdyn {

struct SweepParameter {
  std::string path;                ///< key path in the study, as written
  SourceLocation where;            ///< its [[parameter]] table in the sweep file (if any)
  std::optional<double> min, max;  ///< bounds every case value must respect
};

struct SweepPlot {
  std::string x;       ///< a parameter path
  std::string y;       ///< a metric name (kMetricColumns)
  std::string curves;  ///< a parameter path: one curve per value; empty for one curve
  bool log_x = false, log_y = false;
  std::string name;  ///< file name without extension
};

struct SweepDefinition {
  std::string path;            ///< the sweep file as given (empty for a sweep built in code)
  std::string title;           ///< default: the file's stem
  std::string study_path;      ///< the base study, resolved against the sweep file's folder
  SourceLocation study_where;  ///< where the sweep file names it (for a study that is missing)
  enum class Design { Grid, Zip, MonteCarlo };
  Design design = Design::Grid;
  int samples = 0;         ///< Monte Carlo only
  std::uint64_t seed = 0;  ///< Monte Carlo only
  std::vector<SweepParameter> parameters;
  CaseTable cases;                          ///< one row per case (id = row, from 0)
  std::vector<std::size_t> keep_histories;  ///< case ids whose full outputs are written
  std::vector<SweepPlot> plots;
};

/// "grid", "zip" or "monte_carlo".
std::string_view to_string(SweepDefinition::Design design);

/// Largest number of cases a sweep may have.
inline constexpr std::size_t kMaxSweepCases = 100000;

/// The study of one case from its parameter values (in the sweep's parameter order). Throws
/// InputError for values the study cannot take.
using CaseStudy = std::function<Study(const std::vector<double>& values)>;

/// Cases of a study held in code: the base study with each value set at its key path
/// (set_study_value). An error names the parameter, the case's value and what was wrong.
CaseStudy vary_study(Study base, std::vector<std::string> paths);

/// Throws InputError unless the sweep has a parameter, 1 to kMaxSweepCases cases, and one value
/// per parameter in every case (case_studies and stability_map check it).
void check_cases(const SweepDefinition& sweep);

/// The parameter paths of a sweep, in order.
std::vector<std::string> parameter_paths(const SweepDefinition& sweep);

/// Every case's study, in case order: all made before any runs, so a bad value stops the sweep
/// before it starts.
std::vector<Study> case_studies(const SweepDefinition& sweep, const CaseStudy& study_of);

/// One metric column: its name (a plot's `y`), the kind of quantity, which gives its unit, and
/// its name for a reader (a picture's axis).
struct MetricColumn {
  std::string_view name;
  enum class Quantity { Length, Force, Moment, Work, Time, Count, Ratio } quantity;
  std::string_view meaning;
  std::string_view label;
};

inline constexpr std::array<MetricColumn, 16> kMetricColumns{{
    {"max_radial_displacement", MetricColumn::Quantity::Length,
     "largest sqrt(ux^2 + uy^2) over the probes and recorded times", "Largest radial displacement"},
    {"max_radial_node", MetricColumn::Quantity::Count, "node id of the probe where it occurs",
     "Node of the largest displacement"},
    {"time_of_max_radial", MetricColumn::Quantity::Time, "when it occurs",
     "Time of the largest displacement"},
    {"max_contact_force", MetricColumn::Quantity::Force,
     "largest in-plane force sqrt(Fx^2 + Fy^2) of any interaction", "Largest contact force"},
    {"max_penetration", MetricColumn::Quantity::Length, "largest penetration of any interaction",
     "Largest penetration"},
    {"rub_work", MetricColumn::Quantity::Work, "sum of the interactions' final rub work",
     "Rub work"},
    {"contact_share", MetricColumn::Quantity::Ratio,
     "time average of contacts / contact points (blades in contact share)",
     "Share of blades in contact"},
    {"final_time", MetricColumn::Quantity::Time, "time reached", "Time reached"},
    {"steps", MetricColumn::Quantity::Count, "accepted time steps", "Time steps"},
    {"newton_iterations", MetricColumn::Quantity::Count, "Newton iterations (linear solves)",
     "Newton iterations"},
    {"wall_time", MetricColumn::Quantity::Time, "wall time of the transient analysis", "Wall time"},
    {"max_support_force", MetricColumn::Quantity::Force,
     "largest radial force sqrt(fx^2 + fy^2) any support transmits", "Largest support force"},
    {"max_support_force_node", MetricColumn::Quantity::Count,
     "node id of that support's first node", "Node of the largest support force"},
    {"time_of_max_support_force", MetricColumn::Quantity::Time, "when it occurs",
     "Time of the largest support force"},
    {"max_support_axial_force", MetricColumn::Quantity::Force,
     "largest axial force |fz| any support transmits", "Largest support axial force"},
    {"max_support_moment", MetricColumn::Quantity::Moment,
     "largest bending moment sqrt(mx^2 + my^2) any support transmits", "Largest support moment"},
}};

/// The unit of a metric column in a unit system ("" for counts and ratios).
std::string metric_unit(const MetricColumn& column, UnitSystem system);

/// A metric's axis label: its label and unit, "Largest radial displacement (in)".
std::string metric_label(const MetricColumn& column, UnitSystem system);

/// A parameter's name for a reader, from its key path: a name, what it belongs to, and its unit
/// where the key says it: "interaction[2].stiffness" → {"Contact stiffness, interaction 2",
/// "lbf/in"},
/// "speed.rpm" → {"Speed", "rpm"}, "damping.g" → {"Structural loss factor g", ""}. A key it does
/// not know gives its own words and no unit.
struct ParameterLabel {
  std::string name, unit;
  std::string axis() const;               ///< "Contact stiffness, interaction 2 (lbf/in)"
  std::string value(double value) const;  ///< "Contact stiffness, interaction 2 = 1e+05 lbf/in"
};
ParameterLabel parameter_label(std::string_view path, UnitSystem system);
/// Index of the metric called `name` in kMetricColumns, or −1.
int metric_index(std::string_view name);

struct SweepRecord {
  std::size_t id = 0;           ///< case id, from 0
  std::vector<double> values;   ///< parameter values, in the sweep's order
  std::string status;           ///< completed, diverged, failed or interrupted
  std::vector<double> metrics;  ///< in kMetricColumns order; NaN where there is none (a failure)
  std::string message;          ///< empty when completed
};

/// A run's metrics in kMetricColumns order.
std::vector<double> metric_values(const TransientMetrics& metrics);

/// Runs one case's study. A run that diverges, fails or throws is a record too (status and
/// message say why), so a sweep goes on. Returns nothing if `stop()` turned true during the run
/// (the case is abandoned). `result`, if given, receives the run (e.g. to write its histories).
std::optional<SweepRecord> run_case(std::size_t id, const std::vector<double>& values,
                                    const Study& study, const std::function<bool()>& stop,
                                    const std::function<void(const TransientResult&)>& result = {});

struct SweepControl {
  int threads = 1;
  std::function<bool()> stop;  ///< true stops the sweep (cases not run have no record)
  /// Called on the worker's thread for each recorded case (must be thread-safe).
  std::function<void(const SweepRecord&)> recorded;
};

/// Runs every case of the sweep (studies from `study_of`, all made first) on threads; the
/// records in case order (cases abandoned by a stop are missing).
std::vector<SweepRecord> run_sweep(const SweepDefinition& sweep, const CaseStudy& study_of,
                                   const SweepControl& control = {});

}  // namespace rubdyn
