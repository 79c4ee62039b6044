#include "rubdyn/validation/plowing_runs.hpp"

#include <fmt/format.h>

#include <algorithm>
#include <cmath>
#include <numbers>

#include "io/detail/gnuplot.hpp"
#include "rubdyn/core/units.hpp"
#include "rubdyn/study/run.hpp"
#include "rubdyn/validation/study_runs.hpp"

namespace rubdyn::validation {

Study plowing_study(const ValidationInputs& inputs, const PlowingCase& c, double d) {
  Study s = read_example_study(inputs, "paper/fig11_plowing_base.toml");
  s.damping = c.damping > 0 ? DampingSpec(StructuralDamping{c.damping, std::nullopt})
                            : DampingSpec(NoDamping{});
  s.speed = SpeedProfile::constant(rpm_to_rad_s(c.rpm));
  BladedDiskParameters& p = std::get<BladedDiskParameters>(s.interactions.front().parameters);
  p.plow.coefficient = d;
  p.plow.incidence = c.incidence_deg * std::numbers::pi / 180;
  p.plow.axial_force = c.axial_force;
  s.title = fmt::format("Plowing, D = {:g}, {:g} rpm, {:g} deg, g = {:g}", d, c.rpm,
                        c.incidence_deg, c.damping);
  return s;
}

double plowing_peak(const TransientResult& t) { return peak_radius(t); }

double transient_onset(const ValidationInputs& inputs, const PlowingCase& c, double lo, double hi,
                       PeakSamples* samples) {
  auto peak_at = [&](double d) {
    const double peak = plowing_peak(simulate(plowing_study(inputs, c, d)));
    if (samples) samples->emplace_back(d, peak);
    return peak;
  };
  const double reference = peak_at(1e-6);
  for (int i = 0; i < 7; ++i) {
    const double d = std::sqrt(lo * hi);
    (peak_at(d) > 2 * reference ? hi : lo) = d;
  }
  return std::sqrt(lo * hi);
}

StabilityAlongD::StabilityAlongD(const ValidationInputs& inputs, const PlowingCase& c)
    : inputs_(inputs), case_(c) {
  const Study s = plowing_study(inputs_, c, 1e-6);
  const TransientResult t = simulate(s);
  guess_ = to_rotor_frame(t.final_state.q, s.speed.angle(t.final_state.time));
}

RubStability StabilityAlongD::at(double d) {
  const Study s = plowing_study(inputs_, case_, d);
  const StudySystem built = build(s);
  const RubStability r =
      rub_stability(*built.linear, s.loads, built.interactions, s.speed.speed(0), &guess_);
  guess_ = r.steady;
  return r;
}

double StabilityAlongD::onset(double lo, double hi) {
  at(lo);
  const Vector stable_guess = guess_;
  for (int i = 0; i < 12; ++i) {
    const double d = std::sqrt(lo * hi);
    guess_ = stable_guess;
    (at(d).stable() ? lo : hi) = d;
  }
  return std::sqrt(lo * hi);
}

std::vector<std::string> peak_vs_d_picture(const ValidationInputs& inputs, const std::string& stem,
                                           const std::string& title,
                                           std::vector<PeakCurve> curves) {
  if (!inputs.report) return {};
  const FigureFolder folder = figure_folder(inputs, stem);
  std::string data, plot;
  for (std::size_t k = 0; k < curves.size(); ++k) {
    PeakSamples& s = curves[k].samples;
    std::sort(s.begin(), s.end());
    std::vector<std::vector<double>> rows;
    for (const auto& [d, peak] : s) rows.push_back({d, peak});
    const std::string name = fmt::format("S{}", k);
    data += gnuplot_datablock(name, rows);
    plot += fmt::format("{}${} using 1:2 with linespoints lw 1.5 pt 7 title {}",
                        plot.empty() ? "" : ", ", name, gnuplot_quote(curves[k].title));
  }
  render_gnuplot(data + fmt::format("set title {}\nset logscale xy\nset format x '10^{{%L}}'\n"
                                    "set xlabel 'Plowing coefficient D'\n"
                                    "set ylabel 'Max radial displacement (in)'\nset grid\n"
                                    "set key top left\nplot {}\n",
                                    gnuplot_quote(title), plot),
                 folder.absolute / "peak_vs_d", 1200, 800, kReportPicture);
  return {folder.relative + "/peak_vs_d.png"};
}

}  // namespace rubdyn::validation
