#include "rubdyn/validation/study_runs.hpp"

#include <cmath>

#include "rubdyn/io/transient_output.hpp"
#include "rubdyn/study/run.hpp"

namespace rubdyn::validation {

Study read_example_study(const ValidationInputs& inputs, const std::string& relative) {
  return read_study_file((inputs.examples / relative).string());
}

TransientResult simulate(const Study& study) { return run(study); }

std::vector<double> radial_history(const TransientResult& result) {
  std::vector<double> out;
  const Matrix& d = result.probe_displacement[0];
  for (Index k = 0; k < d.rows(); ++k) out.push_back(std::hypot(d(k, 0), d(k, 1)));
  return out;
}

double peak_radius(const TransientResult& result, double from, double to) {
  double peak = 0;
  const Matrix& d = result.probe_displacement[0];
  for (Index k = 0; k < d.rows(); ++k) {
    const double time = result.time[static_cast<std::size_t>(k)];
    if (time >= from && time <= to) peak = std::max(peak, std::hypot(d(k, 0), d(k, 1)));
  }
  return peak;
}

FigureFolder figure_folder(const ValidationInputs& inputs, const std::string& stem) {
  const std::string relative = "figures/" + stem;
  const std::filesystem::path dir = *inputs.report / relative;
  std::filesystem::create_directories(dir);
  return {dir, relative};
}

std::vector<std::string> run_pictures(const ValidationInputs& inputs, const Study& study,
                                      const TransientResult& result, const std::string& stem) {
  if (!inputs.report) return {};
  const FigureFolder folder = figure_folder(inputs, stem);
  for (const char* name : {"orbit.png", "displacement.png", "contact.png"})
    std::filesystem::remove(folder.absolute / name);  // a stale picture must not pass for this run
  write_transient_pictures(study, result, folder.absolute, kReportPicture);
  std::vector<std::string> out;
  for (const char* name : {"orbit.png", "displacement.png", "contact.png"})
    if (std::filesystem::exists(folder.absolute / name))
      out.push_back(folder.relative + "/" + name);
  return out;
}

}  // namespace rubdyn::validation
