#include "rubdyn/io/campbell_plot.hpp"

#include <fmt/format.h>
#include <algorithm>
#include <cmath>
#include <limits>

#include "io/detail/gnuplot.hpp"
#include "io/detail/plot_series.hpp"
#include "rubdyn/core/units.hpp"
#include "rubdyn/io/modal_output.hpp"

namespace rubdyn {
namespace {

// Each lateral branch a colour of its own (in branch order), its whirl in the dash: forward
// solid, backward dashed, planar or undetermined dash-dotted; other kinds grey and dotted.
constexpr const char* kBranchColours[] = {"#1f5fbf", "#c0392b", "#2e8b57", "#8e44ad", "#d35400",
                                          "#16a085", "#b7950b", "#2c3e50", "#e84393", "#7f8c8d"};

std::string branch_style(const CampbellBranch& br, std::size_t lateral_index) {
  if (br.kind != ModeKind::Lateral || br.points.front().rigid_body)
    return "lc rgb '#888888' dt 4 lw 1.5";
  const char* colour = kBranchColours[lateral_index % std::size(kBranchColours)];
  const int dash = br.whirl == Whirl::Forward ? 1 : br.whirl == Whirl::Backward ? 2 : 5;
  return fmt::format("lc rgb '{}' dt {} lw 2", colour, dash);
}

// Every branch's style, the lateral ones counted in branch order for their colours.
std::vector<std::string> branch_styles(const CampbellResult& r) {
  std::vector<std::string> styles;
  std::size_t lateral = 0;
  for (const CampbellBranch& br : r.branches) {
    styles.push_back(branch_style(br, lateral));
    if (br.kind == ModeKind::Lateral && !br.points.front().rigid_body) ++lateral;
  }
  return styles;
}

// Frame the range the n×/rev lines sweep (plus a margin), but always show the lowest elastic
// branch whole.
double frame_top(const CampbellResult& r, SpeedUnit unit) {
  double hmax = 0;
  for (const ExcitationLine& l : r.lines) hmax = std::max(hmax, l.slope);
  double top = 1.25 * hmax * frequency_in(unit, r.speeds.back());
  for (const CampbellBranch& br : r.branches) {
    if (br.points.front().rigid_body) continue;
    for (const Mode& m : br.points)
      top = std::max(top, 1.1 * frequency_in(unit, m.damped_frequency));
    break;
  }
  return std::max(top, 1e-9);
}

}  // namespace

void plot_campbell(const CampbellResult& r, const std::string& title,
                   const std::filesystem::path& base, PictureStyle style) {
  const auto labels = branch_labels(r);
  const SpeedUnit unit = style.speeds;
  const double fmax = frame_top(r, unit);
  std::string script;
  std::vector<std::string> plots;
  int hidden = 0;  // branches wholly above the frame: left out of the picture, not of the data
  // One spool: "1x/rev"; several: lines and branches named by their spool ("1x HP").
  const bool several = r.spools.size() > 1;
  const std::vector<std::string> spools = spool_names(r);
  const std::vector<std::string> styles = branch_styles(r);
  for (std::size_t b = 0; b < r.branches.size(); ++b) {
    const CampbellBranch& br = r.branches[b];
    const std::string& style = styles[b];
    std::vector<std::vector<double>> rows;
    double lowest = std::numeric_limits<double>::infinity();
    for (std::size_t k = 0; k < r.speeds.size(); ++k) {
      const double hz = frequency_in(unit, br.points[k].damped_frequency);
      rows.push_back({speed_in(unit, r.speeds[k]), hz});
      lowest = std::min(lowest, hz);
    }
    if (lowest > fmax) {
      ++hidden;
      continue;
    }
    const std::string name = fmt::format("B{}", b);
    script += gnuplot_datablock(name, rows);
    plots.push_back(
        fmt::format("${} with lines {} title {}", name, style,
                    gnuplot_quote(fmt::format(
                        "{} ({}, {}{})", labels[b], to_string(br.kind), to_string(br.whirl),
                        several ? ", " + spool_name(spools, br.points.back().spool.spool) : ""))));
  }
  for (const ExcitationLine& l : r.lines) {
    const std::string& spool = r.spools.at(static_cast<std::size_t>(l.spool)).name;
    // n × the speed: in Hz against rpm, n x/60; in rad/s against rad/s, n x.
    plots.push_back(fmt::format("x*{:.10g} with lines lc rgb 'black' dt 3 lw 1 title {}",
                                l.slope * frequency_in(unit, 1.0) / speed_in(unit, 1.0),
                                gnuplot_quote(several ? fmt::format("{:g}x {}", l.harmonic, spool)
                                                      : fmt::format("{:g}x/rev", l.harmonic))));
  }
  int unlabelled = 0;
  if (!r.critical_speeds.empty()) {
    std::vector<std::vector<double>> rows;
    // Labels are placed one by one, each on the side its whirl prefers, else on the other; one
    // that would cover a label already placed (boxes in fractions of the frame) is left out.
    const double x0 = speed_in(unit, r.speeds.front()), x1 = speed_in(unit, r.speeds.back());
    const double width = std::max(x1 - x0, 1e-300);
    struct Box {
      double x, y;  // the label's centre, in fractions of the frame
    };
    std::vector<Box> placed;
    const auto free = [&](Box b) {
      for (const Box& p : placed)
        if (std::abs(p.x - b.x) < 0.075 && std::abs(p.y - b.y) < 0.03) return false;
      return true;
    };
    for (const CriticalSpeed& c : r.critical_speeds) {
      const double rpm = speed_in(unit, c.speed);  // the axis unit
      const double ratio = r.spools.at(static_cast<std::size_t>(c.spool)).speed_ratio;
      const double hz = c.harmonic * std::abs(ratio) * frequency_in(unit, c.speed);
      rows.push_back({rpm, hz});
      if (hz > fmax) continue;
      // Forward crossings prefer above-left, backward ones below-right: pairs stay legible.
      const double fx = (rpm - x0) / width, fy = hz / fmax;
      const Box above{fx - 0.04, fy + 0.025}, below{fx + 0.04, fy - 0.025};
      const bool prefer_above = c.whirl != Whirl::Backward;
      const Box first = prefer_above ? above : below, second = prefer_above ? below : above;
      const bool use_first = free(first);
      if (!use_first && !free(second)) {
        ++unlabelled;
        continue;
      }
      const bool up = use_first ? prefer_above : !prefer_above;
      placed.push_back(up ? above : below);
      script += fmt::format("set label {} at {:.10g},{:.10g} {} offset {} font ',9'\n",
                            gnuplot_quote(speed_text(unit, c.speed)), rpm, hz,
                            up ? "right" : "left", up ? "-0.8,1.2" : "0.8,-1.2");
    }
    if (unlabelled > 0)
      script += fmt::format(
          "set label {} at graph 0.99, graph 0.92 right font ',9' tc rgb '#555555' noenhanced\n",
          gnuplot_quote(fmt::format("{} critical speed(s) not labelled for room: see "
                                    "critical_speeds.csv",
                                    unlabelled)));
    script += gnuplot_datablock("CRIT", rows);
    plots.push_back("$CRIT with points pt 7 ps 1.4 lc rgb 'black' title 'critical speeds'");
  }
  if (hidden > 0)
    script += fmt::format(
        "set label {} at graph 0.99, graph 0.97 right font ',9' tc rgb '#555555'\n",
        gnuplot_quote(fmt::format(
            "{} higher tracked modes are above the frame (see the data files)", hidden)));
  const std::string axis =
      several ? fmt::format("{} speed ({})", r.spools.front().name, speed_unit_name(unit))
              : fmt::format("Rotor speed ({})", speed_unit_name(unit));
  script += fmt::format(
      "set title {}\nset xlabel {}\nset ylabel 'Damped natural frequency ({})'\n"
      "set grid\nset key outside right top\nset xrange [{:.10g}:{:.10g}]\nset yrange [0:{:.10g}]\n",
      gnuplot_quote(title), gnuplot_quote(axis), frequency_unit_name(unit),
      speed_in(unit, r.speeds.front()), speed_in(unit, r.speeds.back()), fmax);
  script += "plot ";
  for (std::size_t i = 0; i < plots.size(); ++i) script += (i ? ", \\\n  " : "") + plots[i];
  script += "\n";
  render_gnuplot(script, base, 1200, 800, style);
}

void plot_log_decrement(const CampbellResult& r, const std::string& title,
                        const std::filesystem::path& base, PictureStyle style) {
  const auto labels = branch_labels(r);
  std::string script;
  std::vector<std::string> plots{"0 with lines lc rgb '#999999' dt 3 notitle"};
  const std::vector<std::string> styles = branch_styles(r);
  for (std::size_t b = 0; b < r.branches.size(); ++b) {
    const CampbellBranch& br = r.branches[b];
    if (br.points.front().rigid_body) continue;  // round-off, no decrement to speak of
    const std::string& line = styles[b];
    std::vector<std::vector<double>> rows;
    for (std::size_t k = 0; k < r.speeds.size(); ++k)
      if (std::isfinite(br.points[k].log_decrement))  // a real eigenvalue has none
        rows.push_back({speed_in(style.speeds, r.speeds[k]), br.points[k].log_decrement});
    if (rows.empty()) continue;
    const std::string name = fmt::format("D{}", b);
    script += gnuplot_datablock(name, rows);
    plots.push_back(
        fmt::format("${} with lines {} title {}", name, line,
                    gnuplot_quote(fmt::format("{} ({}, {})", labels[b], to_string(br.kind),
                                              to_string(br.whirl)))));
  }
  const char* unit = speed_unit_name(style.speeds);
  const std::string axis = r.spools.size() > 1
                               ? fmt::format("{} speed ({})", r.spools.front().name, unit)
                               : fmt::format("Rotor speed ({})", unit);
  script += fmt::format(
      "set title {}\nset xlabel {}\nset ylabel 'Logarithmic decrement'\nset grid\n"
      "set key outside right top\nset xrange [{:.10g}:{:.10g}]\n",
      gnuplot_quote(title), gnuplot_quote(axis), speed_in(style.speeds, r.speeds.front()),
      speed_in(style.speeds, r.speeds.back()));
  script += "plot ";
  for (std::size_t i = 0; i < plots.size(); ++i) script += (i ? ", \\\n  " : "") + plots[i];
  script += "\n";
  render_gnuplot(script, base, 1200, 700, style);
}

}  // namespace rubdyn
