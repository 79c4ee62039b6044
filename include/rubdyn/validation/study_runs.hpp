// What every paper claim does with a committed study: read it, run it, measure the disk's radial
// displacement, and (when a report is written) draw the run's pictures.
#pragma once

#include <string>
#include <vector>

#include "rubdyn/analysis/transient_analysis.hpp"
#include "rubdyn/io/study_reader.hpp"
#include "rubdyn/validation/claim.hpp"

namespace rubdyn::validation {

/// examples/`relative` of the inputs, read.
Study read_example_study(const ValidationInputs& inputs, const std::string& relative);

/// The study's transient run (rubdyn::run).
TransientResult simulate(const Study& study);

/// √(ux² + uy²) of the first probe at every recorded time.
std::vector<double> radial_history(const TransientResult& result);

/// The largest of radial_history over the recorded times in [from, to] s.
double peak_radius(const TransientResult& result, double from = -1e300, double to = 1e300);

/// The run's pictures (PNG) in report/figures/`stem`/ if the inputs name a report; their paths
/// relative to the report's folder (none without a report).
std::vector<std::string> run_pictures(const ValidationInputs& inputs, const Study& study,
                                      const TransientResult& result, const std::string& stem);

/// report/figures/`stem` (created) and its path relative to the report, for other pictures.
struct FigureFolder {
  std::filesystem::path absolute;
  std::string relative;
};
FigureFolder figure_folder(const ValidationInputs& inputs, const std::string& stem);

}  // namespace rubdyn::validation
