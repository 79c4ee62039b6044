#include "rubdyn/validation/reference_rotor.hpp"

#include <fmt/format.h>

#include "rubdyn/core/units.hpp"
#include "rubdyn/io/campbell_plot.hpp"
#include "rubdyn/io/model_reader.hpp"
#include "rubdyn/validation/study_runs.hpp"

namespace rubdyn::validation {

Criticals first_critical_speeds(const RotorModel& model, double lo, double hi, int n) {
  CampbellOptions options;
  for (int k = 0; k < n; ++k) options.speeds.push_back(rpm_to_rad_s(lo + (hi - lo) * k / (n - 1)));
  options.modes = 4;
  Criticals c;
  c.campbell = campbell_diagram(ModalSolver(build_linear_system(model), {}), options);
  for (const CriticalSpeed& cs : c.campbell.critical_speeds) {
    if (cs.whirl == Whirl::Forward && std::isnan(c.forward_rpm))
      c.forward_rpm = rad_s_to_rpm(cs.speed);
    if (cs.whirl == Whirl::Backward && std::isnan(c.backward_rpm))
      c.backward_rpm = rad_s_to_rpm(cs.speed);
  }
  return c;
}

Fig4Measurement measure_fig4(const ValidationInputs& inputs) {
  Fig4Measurement m;
  m.criticals = first_critical_speeds(
      read_model_file((inputs.examples / "reference_rotor/rotor.toml").string()));
  if (inputs.report) {
    const FigureFolder folder = figure_folder(inputs, "reference_rotor_campbell");
    plot_campbell(m.criticals.campbell, "Fig. 4: reference rotor, Campbell diagram",
                  folder.absolute / "campbell", kReportPicture);
    m.pictures.push_back(folder.relative + "/campbell.png");
  }
  return m;
}

std::vector<ClaimResult> fig4_claims(const Fig4Measurement& m) {
  const Criticals& c = m.criticals;
  // "Close to 3000 rpm" (theory.md §8.1): the stand-in was sized to within a few per cent;
  // below the EB estimate; gyroscopic stiffening puts the backward critical below the forward one.
  const bool passed = std::abs(c.forward_rpm - 3000.0) <= 0.03 * 3000.0 && c.forward_rpm < 3070.0 &&
                      c.backward_rpm < c.forward_rpm;
  return {ClaimResult{
      .id = "fig4-first-critical-near-3000",
      .figure = "4",
      .claim = "The sample rotor's first critical speed is about 3000 RPM.",
      .measure = "First forward and backward critical speeds (1x per rev crossings) of the "
                 "reference rotor's Campbell diagram, 0-6000 rpm: forward within 3 % of 3000 "
                 "and below the Euler-Bernoulli estimate 3070 rpm; backward below forward.",
      .numbers = {{"first forward critical", c.forward_rpm, "rpm"},
                  {"first backward critical", c.backward_rpm, "rpm"}},
      .ours = fmt::format("{:.1f} rpm forward, {:.1f} rpm backward", c.forward_rpm, c.backward_rpm),
      .reference = "3000 rpm",
      .status = status_of(passed),
      .passed = passed,
      .note = "",
      .pictures = m.pictures}};
}

}  // namespace rubdyn::validation
