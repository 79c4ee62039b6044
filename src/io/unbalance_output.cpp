#include "rubdyn/io/unbalance_output.hpp"

#include <fmt/format.h>
#include <algorithm>
#include <cmath>

#include "io/detail/gnuplot.hpp"
#include "io/detail/plot_series.hpp"
#include "rubdyn/analysis/support_loads.hpp"
#include "rubdyn/core/error.hpp"
#include "rubdyn/core/units.hpp"

namespace rubdyn {
namespace {

void check(const UnbalanceReport& r) {
  if (r.model == nullptr || r.response == nullptr)
    throw ModelError("unbalance report: model and response are required");
  if (r.response->speeds.size() != r.response->amplitudes.size())
    throw ModelError("unbalance report: one amplitude vector per speed is required");
  const auto nodes = static_cast<Index>(r.model->nodes().size());
  for (Index p : r.probes)
    if (p < 0 || p >= nodes)
      throw ModelError(
          fmt::format("unbalance report: probe position {} is not a node "
                      "of the model ({} nodes)",
                      p, nodes));
}

int node_id(const UnbalanceReport& r, Index p) {
  return r.model->nodes()[static_cast<std::size_t>(p)].id;
}

// The critical speeds given (rpm), in the pictures' speed unit.
std::vector<double> critical_speeds_on_axis(const UnbalanceReport& r) {
  std::vector<double> out;
  for (double rpm : r.critical_speeds_rpm) out.push_back(speed_in(r.speed_unit, rpm_to_rad_s(rpm)));
  return out;
}

std::string critical_speed_marks(const UnbalanceReport& r, double lo, double hi) {
  std::string s;
  for (double rpm : critical_speeds_on_axis(r)) {
    if (rpm < lo || rpm > hi) continue;
    s += fmt::format(
        "set arrow from {0:.10g}, graph 0 to {0:.10g}, graph 1 nohead dt 3 lw 1.2 "
        "lc rgb 'black'\n",
        rpm);
  }
  return s;
}

std::string critical_speed_labels(const UnbalanceReport& r, double lo, double hi) {
  std::string s;
  for (double rpm : r.critical_speeds_rpm) {
    const double at = speed_in(r.speed_unit, rpm_to_rad_s(rpm));
    if (at < lo || at > hi) continue;
    // Rotated along its line, on the left of it: close pairs (1B, 1F) stay legible.
    s += fmt::format(
        "set label {} at {:.10g}, graph 0.03 left rotate by 90 offset -0.6,0 font ',9'\n",
        gnuplot_quote("critical " + speed_text(r.speed_unit, rpm_to_rad_s(rpm))), at);
  }
  return s;
}

// The name of rotor-frame axis k: the global axis ("x", "y" or "z") it is, or "x'", "y'", "z'"
// along a skew rotor axis. The orbits are in the rotor's
// lateral plane, named as the user's frame names it.
std::string axis_name(const RotorModel& model, int k) { return model.rotor_frame().axis_name(k); }

}  // namespace

SupportLoadOrbits support_load_orbits(const Eigen::Matrix<Complex, 6, 1>& load,
                                      double reference_angle) {
  // node_orbit on a 6-vector holding the force (then the moment) where a node's ux, uy are.
  ComplexVector f = ComplexVector::Zero(kDofsPerNode), m = ComplexVector::Zero(kDofsPerNode);
  f.head<2>() = load.head<2>();
  m.head<2>() = load.segment<2>(3);
  return {node_orbit(f, 0, reference_angle), node_orbit(m, 0, reference_angle), std::abs(load[2]),
          std::abs(load[5])};
}

std::string unbalance_supports_csv(const UnbalanceReport& r) {
  check(r);
  const UnitNames u = unit_names(r.model->units());
  std::string out = fmt::format(
      // Support names are letters, digits, '_' and '-' (the model reader's rule): no quoting.
      "speed_rpm,speed_rad_s,support,node,f{2}_amplitude_{0},f{2}_phase_lag_deg,f{3}_amplitude_{0},"
      "f{3}_phase_lag_deg,radial_force_major_{0},f{4}_amplitude_{0},m{2}_amplitude_{1},"
      "m{3}_amplitude_{1},bending_moment_major_{1},m{4}_amplitude_{1}\n",
      u.force, u.moment, axis_name(*r.model, 0), axis_name(*r.model, 1), axis_name(*r.model, 2));
  const std::vector<SupportLoadPath> supports = support_load_paths(*r.model);
  const UnbalanceResponse& response = *r.response;
  for (std::size_t k = 0; k < response.speeds.size(); ++k) {
    for (const SupportLoadPath& s : supports) {
      const double w = response.speeds[k];
      const SupportLoadOrbits o = support_load_orbits(
          support_load_amplitude(s, response.amplitudes[k], response.frequency(k)),
          r.reference_angle);
      out += fmt::format(
          "{:.10g},{:.10g},{},{},{:.10g},{:.6f},{:.10g},{:.6f},{:.10g},{:.10g},{:.10g},{:.10g},"
          "{:.10g},{:.10g}\n",
          rad_s_to_rpm(w), w, s.name, node_id(r, s.node), o.force.amplitude_x,
          o.force.phase_lag_x_deg, o.force.amplitude_y, o.force.phase_lag_y_deg,
          o.force.major_semi_axis, o.axial_force, o.moment.amplitude_x, o.moment.amplitude_y,
          o.moment.major_semi_axis, o.torque);
    }
  }
  return out;
}

void plot_unbalance_supports(const UnbalanceReport& r, const std::string& title,
                             const std::filesystem::path& base) {
  check(r);
  const UnitNames u = unit_names(r.model->units());
  const UnbalanceResponse& response = *r.response;
  const std::vector<SupportLoadPath> supports = support_load_paths(*r.model);
  std::string script;
  std::vector<std::string> force_plots, moment_plots;
  for (std::size_t i = 0; i < supports.size(); ++i) {
    std::vector<std::vector<double>> force, moment;
    for (std::size_t k = 0; k < response.speeds.size(); ++k) {
      const double w = response.speeds[k];
      if (!(w > 0)) continue;
      const SupportLoadOrbits o = support_load_orbits(
          support_load_amplitude(supports[i], response.amplitudes[k], response.frequency(k)),
          r.reference_angle);
      // A log axis cannot show zero: such points are left out.
      const double x = speed_in(r.speed_unit, w);
      if (o.force.major_semi_axis > 0) force.push_back({x, o.force.major_semi_axis});
      if (o.moment.major_semi_axis > 0) moment.push_back({x, o.moment.major_semi_axis});
    }
    const auto add = [&](std::vector<std::string>& plots, const std::string& name,
                         const std::vector<std::vector<double>>& rows) {
      if (rows.empty()) return;
      script += gnuplot_datablock(name, rows);
      plots.push_back(fmt::format("${} with lines lc rgb '{}' lw 2 title {}", name,
                                  series_colour(i), gnuplot_quote(supports[i].name)));
    };
    add(force_plots, fmt::format("F{}", i), force);
    add(moment_plots, fmt::format("M{}", i), moment);
  }
  double lo = 0, hi = 1;
  for (double w : response.speeds)
    if (w > 0) {
      hi = std::max(hi, speed_in(r.speed_unit, w));
      lo = lo > 0 ? std::min(lo, speed_in(r.speed_unit, w)) : speed_in(r.speed_unit, w);
    }
  script += fmt::format("set multiplot layout 2,1 title {} font ',13'\n", gnuplot_quote(title));
  script += "set grid\nset lmargin 14\nset rmargin 4\nset format y '%.0e'\n";
  if (hi > lo) script += fmt::format("set xrange [{:.10g}:{:.10g}]\n", lo, hi);
  script += critical_speed_marks(r, lo, hi) + critical_speed_labels(r, lo, hi);
  const auto panel = [&](const std::vector<std::string>& plots, const std::string& ylabel) {
    script += fmt::format("set ylabel {}\n", gnuplot_quote(ylabel));
    if (plots.empty()) {
      script += "set yrange [0:1]\nplot 0 with lines lc rgb 'white' notitle\nset autoscale y\n";
    } else {
      script += "set logscale y\nset key top left box opaque\n" + join_plots(plots) +
                "unset logscale y\n";
    }
  };
  script += "unset xlabel\n";
  panel(force_plots, fmt::format("Radial force, orbit major semi-axis ({})", u.force));
  script +=
      fmt::format("unset label\nset xlabel 'Rotor speed ({})'\n", speed_unit_name(r.speed_unit));
  panel(moment_plots, fmt::format("Bending moment, major semi-axis ({})", u.moment));
  script += "unset multiplot\n";
  render_gnuplot(script, base, 1200, 1000);
}

std::string unbalance_csv(const UnbalanceReport& r) {
  check(r);
  const std::string L = unit_names(r.model->units()).length;
  std::string out = fmt::format(
      "speed_rpm,speed_rad_s,node,u{1}_amplitude_{0},u{1}_phase_lag_deg,u{2}_amplitude_{0},"
      "u{2}_phase_lag_deg,major_semi_axis_{0}\n",
      L, axis_name(*r.model, 0), axis_name(*r.model, 1));
  const UnbalanceResponse& u = *r.response;
  for (std::size_t k = 0; k < u.speeds.size(); ++k) {
    for (Index p : r.probes) {
      const NodeOrbit o = node_orbit(u.amplitudes[k], p, r.reference_angle);
      out += fmt::format("{:.10g},{:.10g},{},{:.10g},{:.6f},{:.10g},{:.6f},{:.10g}\n",
                         rad_s_to_rpm(u.speeds[k]), u.speeds[k], node_id(r, p), o.amplitude_x,
                         o.phase_lag_x_deg, o.amplitude_y, o.phase_lag_y_deg, o.major_semi_axis);
    }
  }
  return out;
}

void plot_unbalance_bode(const UnbalanceReport& r, const std::string& title,
                         const std::filesystem::path& base) {
  check(r);
  const UnbalanceResponse& u = *r.response;
  const std::string L = unit_names(r.model->units()).length;
  std::vector<std::size_t> ks;  // speeds with a response (Ω > 0)
  for (std::size_t k = 0; k < u.speeds.size(); ++k)
    if (u.speeds[k] > 0) ks.push_back(k);

  std::string script;
  std::vector<std::string> amp_plots, phase_plots;
  for (std::size_t i = 0; i < r.probes.size(); ++i) {
    const Index p = r.probes[i];
    std::vector<double> lag_x, lag_y;
    std::vector<std::vector<double>> amp_x, amp_y;
    for (std::size_t k : ks) {
      const NodeOrbit o = node_orbit(u.amplitudes[k], p, r.reference_angle);
      const double rpm = speed_in(r.speed_unit, u.speeds[k]);
      lag_x.push_back(o.phase_lag_x_deg);
      lag_y.push_back(o.phase_lag_y_deg);
      // A log axis cannot show zero: such points are left out.
      if (o.amplitude_x > 0) amp_x.push_back({rpm, o.amplitude_x});
      if (o.amplitude_y > 0) amp_y.push_back({rpm, o.amplitude_y});
    }
    const std::vector<double> ux = unwrap_degrees(lag_x), uy = unwrap_degrees(lag_y);
    std::vector<std::vector<double>> ph_x, ph_y;
    for (std::size_t j = 0; j < ks.size(); ++j) {
      const double rpm = speed_in(r.speed_unit, u.speeds[ks[j]]);
      ph_x.push_back({rpm, ux[j]});
      ph_y.push_back({rpm, uy[j]});
    }
    const int id = node_id(r, p);
    const std::string c = series_colour(i);
    const auto add = [&](std::vector<std::string>& plots, const std::string& name,
                         const std::vector<std::vector<double>>& rows, const char* dash,
                         const std::string& label) {
      if (rows.empty()) return;
      script += gnuplot_datablock(name, rows);
      plots.push_back(fmt::format("${} with lines lc rgb '{}' dt {} lw 2 title {}", name, c, dash,
                                  gnuplot_quote(label)));
    };
    const std::string gx = axis_name(*r.model, 0), gy = axis_name(*r.model, 1);
    add(amp_plots, fmt::format("AX{}", i), amp_x, "1", fmt::format("node {} u{}", id, gx));
    add(amp_plots, fmt::format("AY{}", i), amp_y, "2", fmt::format("node {} u{}", id, gy));
    add(phase_plots, fmt::format("PX{}", i), ph_x, "1", fmt::format("node {} u{}", id, gx));
    add(phase_plots, fmt::format("PY{}", i), ph_y, "2", fmt::format("node {} u{}", id, gy));
  }

  const double lo = ks.empty() ? 0.0 : speed_in(r.speed_unit, u.speeds[ks.front()]);
  const double hi = ks.empty() ? 1.0 : speed_in(r.speed_unit, u.speeds[ks.back()]);
  script += fmt::format("set multiplot layout 2,1 title {} font ',13'\n", gnuplot_quote(title));
  script += "set grid\nset lmargin 14\nset rmargin 4\n";
  if (hi > lo) script += fmt::format("set xrange [{:.10g}:{:.10g}]\n", lo, hi);
  script += critical_speed_marks(r, lo, hi);
  // Top: amplitude.
  script += critical_speed_labels(r, lo, hi);
  script += fmt::format(
      "set ylabel 'Amplitude ({})'\nset format y '%.0e'\nset key top left box opaque\n"
      "unset xlabel\n",
      L);
  if (amp_plots.empty()) {
    script +=
        "set yrange [0:1]\nset label 'no response at these speeds' at graph 0.5, graph 0.5 "
        "center\n";
    script += "plot 0 with lines lc rgb 'white' notitle\nunset label\nset autoscale y\n";
  } else {
    script += "set logscale y\n" + join_plots(amp_plots) + "unset logscale y\n";
  }
  // Bottom: phase lag.
  script +=
      fmt::format("unset label\nset format y '%g'\nunset key\nset xlabel 'Rotor speed ({})'\n",
                  speed_unit_name(r.speed_unit));
  script +=
      fmt::format("set ylabel {}\n",
                  gnuplot_quote(r.reference_label.empty()
                                    ? std::string("Phase lag (deg)")
                                    : fmt::format("Phase lag behind {} (deg)", r.reference_label)));
  if (phase_plots.empty()) {
    script += "set yrange [0:180]\nplot 0 with lines lc rgb 'white' notitle\n";
  } else {
    script += "set ytics 45\n" + join_plots(phase_plots);
  }
  script += "unset multiplot\n";
  render_gnuplot(script, base, 1200, 1000);
}

void plot_unbalance_polar(const UnbalanceReport& r, Index probe, const std::string& title,
                          const std::filesystem::path& base) {
  check(r);
  const UnbalanceResponse& u = *r.response;
  const auto nodes = static_cast<Index>(r.model->nodes().size());
  if (probe < 0 || probe >= nodes)
    throw ModelError(fmt::format("polar plot: node position {} is not in the model", probe));
  const std::string L = unit_names(r.model->units()).length;
  const Complex turn = std::polar(1.0, -r.reference_angle);
  const auto value = [&](std::size_t k) {
    return u.amplitudes[k][global_dof(probe, Dof::Ux)] * turn;
  };
  std::vector<std::vector<double>> curve;
  for (std::size_t k = 0; k < u.speeds.size(); ++k)
    curve.push_back({value(k).real(), value(k).imag()});

  std::string script = gnuplot_datablock("NYQ", curve);
  std::vector<std::string> plots{fmt::format(
      "$NYQ with lines lc rgb '{}' lw 2 title {}", series_colour(0),
      gnuplot_quote(fmt::format("node {} u{}", node_id(r, probe), axis_name(*r.model, 0))))};

  // Speeds labelled at about nine points evenly spaced along the curve (not along the speed
  // list: away from resonance the curve barely moves), skipping any within 4 % of the curve's
  // extent of one already labelled.
  const std::size_t n = u.speeds.size();
  if (n > 0) {
    std::vector<double> arc(n, 0.0);
    double extent = 0;
    for (std::size_t k = 0; k < n; ++k) {
      extent = std::max(extent, std::abs(value(k)));
      if (k > 0) arc[k] = arc[k - 1] + std::abs(value(k) - value(k - 1));
    }
    constexpr int kMarks = 8;
    std::vector<std::vector<double>> rows;
    std::vector<Complex> placed;
    for (int j = 0; j <= kMarks; ++j) {
      const double target = arc.back() * j / kMarks;
      const std::size_t k = static_cast<std::size_t>(
          std::lower_bound(arc.begin(), arc.end(), target * (1 - 1e-12)) - arc.begin());
      const Complex v = value(std::min(k, n - 1));
      bool crowded = false;
      for (const Complex& p : placed) crowded = crowded || std::abs(v - p) < 0.04 * 2 * extent;
      if (crowded && j > 0) continue;
      placed.push_back(v);
      rows.push_back({v.real(), v.imag()});
      script += fmt::format("set label {} at {:.10g},{:.10g} left offset 0.7,0.7 font ',9'\n",
                            gnuplot_quote(speed_text(r.speed_unit, u.speeds[std::min(k, n - 1)])),
                            v.real(), v.imag());
    }
    script += gnuplot_datablock("MARKS", rows);
    plots.push_back(
        fmt::format("$MARKS with points pt 6 ps 1.2 lc rgb '{}' notitle", series_colour(0)));
  }

  // Critical speeds, interpolated linearly between the neighbouring solved speeds.
  std::vector<std::vector<double>> crit;
  for (double rpm : r.critical_speeds_rpm) {
    const double w = rpm_to_rad_s(rpm);
    for (std::size_t k = 0; k + 1 < n; ++k) {
      if (!(u.speeds[k] <= w && w <= u.speeds[k + 1])) continue;
      const double t = (w - u.speeds[k]) / (u.speeds[k + 1] - u.speeds[k]);
      const Complex v = (1 - t) * value(k) + t * value(k + 1);
      crit.push_back({v.real(), v.imag()});
      script +=
          fmt::format("set label {} at {:.10g},{:.10g} right offset -0.8,-0.8 font ',9'\n",
                      gnuplot_quote("critical " + speed_text(r.speed_unit, w)), v.real(), v.imag());
      break;
    }
  }
  if (!crit.empty()) {
    script += gnuplot_datablock("CRIT", crit);
    plots.push_back("$CRIT with points pt 7 ps 1.4 lc rgb 'black' title 'critical speeds'");
  }
  if (!r.reference_label.empty())
    script += fmt::format(
        "set label {} at screen 0.02, screen 0.02 left font ',9' tc rgb '#555555'\n",
        gnuplot_quote(fmt::format("phase reference: {}; a lag turns the point clockwise",
                                  r.reference_label)));
  // A square window about the curve, equal scales: a response with little imaginary part (an
  // undamped rotor's is real) stays a line inside the square instead of squashing the picture.
  double lo_x = 0, hi_x = 0, lo_y = 0, hi_y = 0;
  for (const auto& p : curve) {
    lo_x = std::min(lo_x, p[0]);
    hi_x = std::max(hi_x, p[0]);
    lo_y = std::min(lo_y, p[1]);
    hi_y = std::max(hi_y, p[1]);
  }
  const double half = 0.55 * std::max({hi_x - lo_x, hi_y - lo_y, 1e-300});
  const double cx = (lo_x + hi_x) / 2, cy = (lo_y + hi_y) / 2;
  script += fmt::format(
      "set title {0}\nset xlabel 'Re u{7} ({1})'\nset ylabel 'Im u{7} ({2})'\nset size ratio -1\n"
      "set xrange [{3:.10g}:{4:.10g}]\nset yrange [{5:.10g}:{6:.10g}]\n"
      "set grid\nset xzeroaxis lt -1\nset yzeroaxis lt -1\n"
      "set key top left box opaque\nset bmargin 5\n",
      gnuplot_quote(title), L, L, cx - half, cx + half, cy - half, cy + half,
      axis_name(*r.model, 0));
  script += join_plots(plots);
  render_gnuplot(script, base, 1000, 1000);
}

}  // namespace rubdyn
