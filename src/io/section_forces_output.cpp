#include "rubdyn/io/section_forces_output.hpp"

#include <fmt/format.h>
#include <algorithm>
#include <array>

#include "io/detail/gnuplot.hpp"
#include "io/detail/plot_series.hpp"
#include "rubdyn/core/units.hpp"

namespace rubdyn {
namespace {

const Node& node(const RotorModel& m, Index position) {
  return m.nodes()[static_cast<std::size_t>(position)];
}

// Each element end: its node, the element's number and its side.
template <class Resultant, class Row>
void for_each_end(const std::vector<ShaftSectionForces<Resultant>>& s, Row row) {
  for (const auto& e : s) {
    row(e, e.start, "start", e.at_start);
    row(e, e.end, "end", e.at_end);
  }
}

// Segments along z, one per element: value(i, start) of the i-th element at its start and end,
// a blank line between elements (gnuplot breaks the line there).
template <class Resultant, class Value>
std::string segments(const RotorModel& model, const std::vector<ShaftSectionForces<Resultant>>& s,
                     Value value) {
  std::string rows;
  for (std::size_t i = 0; i < s.size(); ++i)
    rows += fmt::format("{:.10g} {:.10g}\n{:.10g} {:.10g}\n\n", node(model, s[i].start).z,
                        value(i, true), node(model, s[i].end).z, value(i, false));
  return rows;
}

std::string block(const std::string& name, const std::string& rows) {
  return fmt::format("${} << EOD\n{}EOD\n", name, rows);
}

// The name of rotor-frame axis k: the global axis ("x", "y" or "z") it is, or "x'", "y'", "z'"
// along a skew rotor axis. The shafts run along the rotor
// frame's z and bend in its x and y, named as the user's frame names them.
std::string axis_name(const RotorModel& model, int k) { return model.rotor_frame().axis_name(k); }

void two_panels(const std::string& data, const std::string& top, const std::string& top_label,
                const std::string& bottom, const std::string& bottom_label,
                const std::string& axial_label, const std::string& title,
                const std::filesystem::path& base) {
  std::string script = data;
  script += fmt::format("set multiplot layout 2,1 title {} font ',13'\n", gnuplot_quote(title));
  script += "set grid\nset lmargin 14\nset rmargin 4\nset key top right box opaque noenhanced\n";
  script += fmt::format("set xzeroaxis lt -1\nunset xlabel\nset ylabel {}\nplot {}\n",
                        gnuplot_quote(top_label), top);
  script += fmt::format("set xlabel {}\nset ylabel {}\nplot {}\nunset multiplot\n",
                        gnuplot_quote(axial_label), gnuplot_quote(bottom_label), bottom);
  render_gnuplot(script, base, 1200, 900);
}

}  // namespace

std::string static_section_forces_csv(const RotorModel& model,
                                      const std::vector<ShaftSectionForces<SectionResultant>>& s) {
  const UnitNames u = unit_names(model.units());
  std::string csv = fmt::format(
      "element,node,{5}_{0},side,shear_{3}_{1},shear_{4}_{1},axial_force_{1},moment_{3}_{2},"
      "moment_{4}_{2},torque_{2},shear_{1},bending_moment_{2}\n",
      u.length, u.force, u.moment, axis_name(model, 0), axis_name(model, 1), axis_name(model, 2));
  for_each_end(s, [&](const auto& e, Index n, const char* side, const SectionResultant& r) {
    csv +=
        fmt::format("{},{},{:.10g},{}", e.element + 1, node(model, n).id, node(model, n).z, side);
    for (int c = 0; c < 6; ++c) csv += fmt::format(",{:.10g}", r[c] + 0.0);
    csv += fmt::format(",{:.10g},{:.10g}\n", r.head<2>().norm(), r.segment<2>(3).norm());
  });
  return csv;
}

void plot_static_section_forces(const RotorModel& model,
                                const std::vector<ShaftSectionForces<SectionResultant>>& s,
                                const std::string& title, const std::filesystem::path& base) {
  const UnitNames u = unit_names(model.units());
  const auto component = [&s](int c) {
    return [&s, c](std::size_t i, bool start) { return (start ? s[i].at_start : s[i].at_end)[c]; };
  };
  const std::string data = block("SX", segments(model, s, component(0))) +
                           block("SY", segments(model, s, component(1))) +
                           block("MX", segments(model, s, component(3))) +
                           block("MY", segments(model, s, component(4)));
  const auto curve = [](const char* name, int colour, const std::string& label) {
    return fmt::format("${} with linespoints lc rgb '{}' lw 2 pt 7 ps 0.5 title '{}'", name,
                       series_colour(static_cast<std::size_t>(colour)), label);
  };
  const std::string gx = axis_name(model, 0), gy = axis_name(model, 1);
  two_panels(data,
             curve("SX", 0, fmt::format("shear {}", gx)) + ", " +
                 curve("SY", 1, fmt::format("shear {}", gy)),
             fmt::format("Shear force ({})", u.force),
             curve("MX", 0, fmt::format("moment about {}", gx)) + ", " +
                 curve("MY", 1, fmt::format("moment about {}", gy)),
             fmt::format("Bending moment ({})", u.moment),
             fmt::format("{} ({})", axis_name(model, 2), u.length), title, base);
}

UnbalanceSectionForces unbalance_section_forces(const UnbalanceReport& report,
                                                const LinearRotorSystem& system) {
  UnbalanceSectionForces out;
  const UnbalanceResponse& r = *report.response;
  std::vector<double> frequencies;
  for (std::size_t k = 0; k < r.speeds.size(); ++k) frequencies.push_back(r.frequency(k));
  out.per_speed =
      harmonic_section_forces(*report.model, system, r.amplitudes, frequencies, r.speeds);
  out.modal_damping_left_out = std::holds_alternative<ModalDamping>(report.model->damping());
  return out;
}

std::string unbalance_section_forces_csv(const UnbalanceReport& report,
                                         const UnbalanceSectionForces& forces) {
  const RotorModel& model = *report.model;
  const UnitNames u = unit_names(model.units());
  std::string csv = fmt::format(
      "speed_rpm,speed_rad_s,element,node,{3}_{0},side,shear_major_{1},bending_moment_major_{2},"
      "axial_force_amplitude_{1},torque_amplitude_{2}\n",
      u.length, u.force, u.moment, axis_name(model, 2));
  for (std::size_t k = 0; k < forces.per_speed.size(); ++k) {
    const double w = report.response->speeds[k];
    for_each_end(forces.per_speed[k].elements,
                 [&](const auto& e, Index n, const char* side, const HarmonicSectionResultant& r) {
                   const SupportLoadOrbits o = support_load_orbits(r, report.reference_angle);
                   csv += fmt::format(
                       "{:.10g},{:.10g},{},{},{:.10g},{},{:.10g},{:.10g},{:.10g},{:.10g}\n",
                       rad_s_to_rpm(w), w, e.element + 1, node(model, n).id, node(model, n).z, side,
                       o.force.major_semi_axis, o.moment.major_semi_axis, o.axial_force, o.torque);
                 });
  }
  return csv;
}

void plot_unbalance_section_forces(const UnbalanceReport& report,
                                   const UnbalanceSectionForces& forces, const std::string& title,
                                   const std::filesystem::path& base) {
  if (forces.per_speed.empty()) return;
  const RotorModel& model = *report.model;
  const UnitNames u = unit_names(model.units());
  // The envelope: at each element end, the largest semi-axes over the speeds (every speed lists
  // the same elements in the same order). [i][0] at the start, [i][1] at the end.
  const auto& elements = forces.per_speed.front().elements;
  std::vector<std::array<double, 2>> shear(elements.size()), moment(elements.size());
  for (const auto& speed : forces.per_speed)
    for (std::size_t i = 0; i < elements.size(); ++i)
      for (int side = 0; side < 2; ++side) {
        const auto& e = speed.elements.at(i);
        const SupportLoadOrbits o =
            support_load_orbits(side == 0 ? e.at_start : e.at_end, report.reference_angle);
        shear[i][side] = std::max(shear[i][side], o.force.major_semi_axis);
        moment[i][side] = std::max(moment[i][side], o.moment.major_semi_axis);
      }
  const auto of = [](const std::vector<std::array<double, 2>>& v) {
    return [&v](std::size_t i, bool start) { return v[i][start ? 0 : 1]; };
  };
  const std::string data = block("V", segments(model, elements, of(shear))) +
                           block("M", segments(model, elements, of(moment)));
  const auto curve = [](const char* name) {
    return fmt::format(
        "${} with linespoints lc rgb '{}' lw 2 pt 7 ps 0.5 title 'largest over the "
        "speeds'",
        name, series_colour(0));
  };
  two_panels(data, curve("V"), fmt::format("Shear force amplitude ({})", u.force), curve("M"),
             fmt::format("Bending moment amplitude ({})", u.moment),
             fmt::format("{} ({})", axis_name(*report.model, 2), u.length), title, base);
}

}  // namespace rubdyn
