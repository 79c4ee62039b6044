#include "rubdyn/io/mode_shape_plot.hpp"

#include <fmt/format.h>
#include <fmt/ranges.h>

#include <algorithm>
#include <cmath>

#include "io/detail/gnuplot.hpp"
#include "rubdyn/core/units.hpp"
#include "rubdyn/io/modal_output.hpp"

namespace rubdyn {
namespace {

// Which DOF of each node a mode's picture shows.
Dof shown_dof(const Mode& mode) {
  if (mode.kind == ModeKind::Axial) return Dof::Uz;
  if (mode.kind == ModeKind::Torsional) return Dof::Rz;
  double x = 0, y = 0;
  for (Index i = 0; i + kDofsPerNode <= mode.shape.size(); i += kDofsPerNode) {
    x += std::norm(mode.shape[i + static_cast<Index>(Dof::Ux)]);
    y += std::norm(mode.shape[i + static_cast<Index>(Dof::Uy)]);
  }
  return x >= y ? Dof::Ux : Dof::Uy;
}

// Distinct colours for the spools, in order; the nodes of no spool in grey.
constexpr const char* kSpoolColours[] = {"#1f5fbf", "#c0392b", "#2e8b57", "#8e44ad", "#d35400"};

}  // namespace

std::vector<double> deflected_shape(const Mode& mode) {
  const Index nodes = mode.shape.size() / kDofsPerNode;
  const auto dof = static_cast<Index>(shown_dof(mode));
  Complex largest{0.0, 0.0};
  for (Index n = 0; n < nodes; ++n) {
    const Complex v = mode.shape[n * kDofsPerNode + dof];
    if (std::abs(v) > std::abs(largest)) largest = v;
  }
  std::vector<double> out(static_cast<std::size_t>(nodes), 0.0);
  if (std::abs(largest) == 0.0) return out;
  const Complex turn = std::conj(largest) / std::abs(largest);
  double top = 0;
  for (Index n = 0; n < nodes; ++n) {
    out[static_cast<std::size_t>(n)] = (mode.shape[n * kDofsPerNode + dof] * turn).real();
    top = std::max(top, std::abs(out[static_cast<std::size_t>(n)]));
  }
  for (double& v : out) v /= top;
  return out;
}

void plot_mode_shapes(const RotorModel& model, const ModalResult& result, const std::string& title,
                      const std::filesystem::path& base, std::size_t count, PictureStyle style) {
  std::vector<const Mode*> shown;
  for (const Mode& m : result.modes)
    if (!m.rigid_body && !m.spurious && m.shape.size() == model.dof_count() && shown.size() < count)
      shown.push_back(&m);
  if (shown.empty()) return;
  const auto& spools = model.spools();
  // Each spool's nodes in z order (a line along its shaft), and the nodes of no spool.
  std::vector<std::vector<Index>> lines(spools.size() + 1);
  for (std::size_t n = 0; n < model.nodes().size(); ++n) {
    const int s = model.node_spools()[n];
    lines[s == kNoSpool ? spools.size() : static_cast<std::size_t>(s)].push_back(
        static_cast<Index>(n));
  }
  for (auto& l : lines)
    std::stable_sort(l.begin(), l.end(), [&](Index a, Index b) {
      return model.nodes()[static_cast<std::size_t>(a)].z <
             model.nodes()[static_cast<std::size_t>(b)].z;
    });
  const std::size_t rows = (shown.size() + 1) / 2;
  const std::string length = unit_names(model.units()).length;
  std::string script = fmt::format(
      "set multiplot layout {},2 title {} font ',13'\nset grid\nset yrange [-1.15:1.15]\n"
      "set xlabel {}\nset key bottom right font ',9'\n",
      rows, gnuplot_quote(title),
      gnuplot_quote(fmt::format("{} ({})", model.rotor_frame().axis_name(2), length)));
  for (std::size_t k = 0; k < shown.size(); ++k) {
    const Mode& m = *shown[k];
    const std::vector<double> shape = deflected_shape(m);
    const Dof dof = shown_dof(m);
    std::vector<std::string> plots{"0 with lines lc rgb '#999999' dt 3 notitle"};
    for (std::size_t s = 0; s < lines.size(); ++s) {
      if (lines[s].empty()) continue;
      std::vector<std::vector<double>> rows_data;
      for (Index n : lines[s])
        rows_data.push_back(
            {model.nodes()[static_cast<std::size_t>(n)].z, shape[static_cast<std::size_t>(n)]});
      const std::string name = fmt::format("M{}S{}", k, s);
      script += gnuplot_datablock(name, rows_data);
      const bool still = s == spools.size();
      const std::string label = still ? "not turning" : spools[s].name;
      plots.push_back(fmt::format("${} with {} lc rgb '{}' lw 2 pt 7 ps 0.6 title {}", name,
                                  still ? "points" : "linespoints",
                                  still ? "#777777" : kSpoolColours[s % std::size(kSpoolColours)],
                                  gnuplot_quote(label)));
    }
    const std::string whirl = m.whirl == Whirl::Forward || m.whirl == Whirl::Backward
                                  ? fmt::format(", {}", to_string(m.whirl))
                                  : "";
    const std::string spool =
        spools.size() > 1
            ? fmt::format(", {} {:.0f} %", spool_name(result.spool_names, m.spool.spool),
                          100 * m.spool.share)
            : "";
    script += fmt::format(
        "set title {}\nset ylabel {}\nplot {}\n",
        gnuplot_quote(fmt::format(
            "mode {}: {:.2f} Hz, {}{}{}, zeta {:.4f}",
            static_cast<std::size_t>(&m - result.modes.data()) + 1,
            rad_s_to_hz(m.damped_frequency > 0 ? m.damped_frequency : m.natural_frequency),
            to_string(m.kind), whirl, spool,
            std::abs(m.damping_ratio) < 5e-5 ? 0.0 : m.damping_ratio)),
        gnuplot_quote(model.rotor_frame().dof_name(dof)),
        fmt::format("{}", fmt::join(plots, ", ")));
  }
  script += "unset multiplot\n";
  render_gnuplot(script, base, 1400, static_cast<int>(320 * rows + 60), style);
}

}  // namespace rubdyn
