#include "rubdyn/io/frequency_response_output.hpp"

#include <fmt/format.h>
#include <cmath>
#include <numbers>

#include "io/detail/gnuplot.hpp"
#include "io/detail/plot_series.hpp"
#include "rubdyn/core/error.hpp"
#include "rubdyn/core/units.hpp"

namespace rubdyn {
namespace {

void check(const FrequencyResponseReport& r) {
  if (r.model == nullptr || r.response == nullptr)
    throw ModelError("frequency response report: model and response are required");
  if (r.response->frequencies.size() != r.response->amplitudes.size())
    throw ModelError("frequency response report: one amplitude vector per frequency is required");
  if (r.responses.empty()) throw ModelError("frequency response report: no response DOF given");
  for (Index d : r.responses)
    if (d < 0 || d >= r.model->dof_count())
      throw ModelError(fmt::format("frequency response report: DOF {} is not in the model", d));
}

bool is_rotation(Index dof) { return dof % kDofsPerNode >= static_cast<Index>(Dof::Rx); }

// "n12_uy": the user's node id and the DOF's name.
std::string dof_label(const RotorModel& model, Index dof, const char* separator) {
  return fmt::format("n{}{}{}", model.nodes()[static_cast<std::size_t>(dof / kDofsPerNode)].id,
                     separator, model.rotor_frame().dof_name(static_cast<Dof>(dof % kDofsPerNode)));
}

// arg Q in degrees, with −0 written as 0.
double phase_deg(Complex q) { return std::arg(q) * 180.0 / std::numbers::pi + 0.0; }

}  // namespace

std::string response_unit(const RotorModel& model, Index dof) {
  return is_rotation(dof) ? "rad" : unit_names(model.units()).length;
}

std::string frequency_response_csv(const FrequencyResponseReport& r) {
  check(r);
  std::string csv = "frequency_hz,frequency_rad_s";
  for (Index d : r.responses) {
    const std::string n = dof_label(*r.model, d, "_"), u = response_unit(*r.model, d);
    csv += fmt::format(",{0}_amplitude_{1},{0}_phase_deg,{0}_real_{1},{0}_imag_{1}", n, u);
  }
  csv += '\n';
  const FrequencyResponse& f = *r.response;
  for (std::size_t k = 0; k < f.frequencies.size(); ++k) {
    csv += fmt::format("{:.10g},{:.10g}", rad_s_to_hz(f.frequencies[k]), f.frequencies[k]);
    for (Index d : r.responses) {
      const Complex q = f.amplitudes[k][d];
      // + 0.0 writes a −0 as 0.
      csv += fmt::format(",{:.10g},{:.10g},{:.10g},{:.10g}", std::abs(q), phase_deg(q),
                         q.real() + 0.0, q.imag() + 0.0);
    }
    csv += '\n';
  }
  return csv;
}

void plot_frequency_response(const FrequencyResponseReport& r, const std::string& title,
                             const std::filesystem::path& base) {
  check(r);
  const FrequencyResponse& f = *r.response;
  const std::string L = unit_names(r.model->units()).length;
  bool translations = false, rotations = false;
  for (Index d : r.responses) (is_rotation(d) ? rotations : translations) = true;
  std::string script;
  std::vector<std::string> amplitude_plots, phase_plots;
  for (std::size_t i = 0; i < r.responses.size(); ++i) {
    const Index d = r.responses[i];
    std::vector<double> wrapped;
    std::vector<std::vector<double>> amplitude, phase;
    for (std::size_t k = 0; k < f.frequencies.size(); ++k) {
      const Complex q = f.amplitudes[k][d];
      const double hz = frequency_in(r.frequency_unit, f.frequencies[k]);
      if (std::abs(q) > 0) amplitude.push_back({hz, std::abs(q)});  // a log axis shows no zero
      wrapped.push_back(-phase_deg(q));  // unwrapped as a lag: a resonance turns the phase down
    }
    const std::vector<double> lag = unwrap_degrees(wrapped);
    for (std::size_t k = 0; k < f.frequencies.size(); ++k)
      phase.push_back({frequency_in(r.frequency_unit, f.frequencies[k]), -lag[k]});
    const std::string label = gnuplot_quote(dof_label(*r.model, d, " "));
    // Rotations on the right-hand axis when displacements share the picture.
    const char* axes = rotations && translations && is_rotation(d) ? "x1y2" : "x1y1";
    const char* dash = is_rotation(d) ? "2" : "1";
    if (!amplitude.empty()) {
      script += gnuplot_datablock(fmt::format("A{}", i), amplitude);
      amplitude_plots.push_back(
          fmt::format("$A{} axes {} with lines lc rgb '{}' dt {} lw 2 title {}", i, axes,
                      series_colour(i), dash, label));
    }
    script += gnuplot_datablock(fmt::format("P{}", i), phase);
    phase_plots.push_back(fmt::format("$P{} with lines lc rgb '{}' dt {} lw 2 title {}", i,
                                      series_colour(i), dash, label));
  }
  script += fmt::format("set multiplot layout 2,1 title {} font ',13'\n", gnuplot_quote(title));
  script += "set grid\nset lmargin 14\nset rmargin 14\nset key top right box opaque noenhanced\n";
  script += fmt::format("set ylabel '{}'\nset format y '%.0e'\nset logscale y\nunset xlabel\n",
                        translations ? fmt::format("Displacement amplitude ({})", L)
                                     : std::string("Rotation amplitude (rad)"));
  if (rotations && translations)
    script +=
        "set y2label 'Rotation amplitude (rad), dashed'\nset y2tics\nset format y2 '%.0e'\n"
        "set logscale y2\n";
  if (amplitude_plots.empty())
    script += "unset logscale y\nset yrange [0:1]\nplot 0 with lines lc rgb 'white' notitle\n";
  else
    script += join_plots(amplitude_plots);
  script +=
      "unset logscale y\nunset logscale y2\nunset y2tics\nunset y2label\nset autoscale y\n"
      "set format y '%g'\nunset key\n";
  script += fmt::format(
      "set xlabel 'Excitation frequency ({})'\nset ylabel 'Phase of the response (deg)'\n"
      "set ytics 45\n",
      frequency_unit_name(r.frequency_unit));
  script += join_plots(phase_plots);
  script += "unset multiplot\n";
  render_gnuplot(script, base, 1200, 1000);
}

}  // namespace rubdyn
