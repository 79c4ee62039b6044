#include "rubdyn/io/stability_output.hpp"

#include <fmt/format.h>
#include <algorithm>
#include <cmath>
#include <filesystem>
#include <nlohmann/json.hpp>

#include "io/detail/atomic_file.hpp"
#include "io/detail/gnuplot.hpp"
#include "rubdyn/io/sweep_table.hpp"

namespace rubdyn {

namespace fs = std::filesystem;

void write_stability_outputs(const SweepDefinition& sweep, const StabilityMap& map,
                             const std::string& dir_name, bool pictures) {
  const fs::path dir(dir_name);
  std::string csv = "case";
  for (const auto& p : sweep.parameters) csv += fmt::format(",{}", p.path);
  csv +=
      ",status,growth_rate_1_s,critical_real_1_s,critical_imag_rotor_frame_rad_s,radius,contacts,"
      "max_penetration,speed_rad_s,message\n";
  for (const StabilityPoint& p : map.points) {
    csv += fmt::format("{}", p.case_id);
    for (double v : p.values) csv += fmt::format(",{}", table_number(v));
    if (p.solved) {
      const RubStability& r = p.result;
      csv += fmt::format(",{},{},{},{},{},{},{},{},\n", r.stable() ? "stable" : "unstable",
                         table_number(r.growth_rate), table_number(r.critical.real()),
                         table_number(r.critical.imag()), table_number(r.radius), r.contacts,
                         table_number(r.max_penetration), table_number(p.speed));
    } else {
      csv += fmt::format(",failed,,,,,,,{},{}\n", table_number(p.speed), csv_field(p.message));
    }
  }
  std::string onsets;
  for (std::size_t k = 1; k < sweep.parameters.size(); ++k)
    onsets += fmt::format("{},", sweep.parameters[k].path);
  onsets += fmt::format("onset_{},low,high,note\n", sweep.parameters.front().path);
  nlohmann::json curves = nlohmann::json::array();
  for (const StabilityCurve& c : map.curves) {
    for (double v : c.values) onsets += fmt::format("{},", table_number(v));
    const std::string note = c.onset                 ? c.note
                             : c.unstable_from_start ? "unstable from the first point"
                                                     : "stable over the range";
    onsets +=
        c.onset ? fmt::format("{},{},{},{}\n", table_number(*c.onset), table_number(c.refined_low),
                              table_number(c.refined_high), csv_field(note))
                : fmt::format(",,,{}\n", csv_field(note));
    curves.push_back({{"values", c.values},
                      {"onset", c.onset ? nlohmann::json(*c.onset) : nlohmann::json(nullptr)},
                      {"note", note}});
  }
  write_file_atomically(dir / "stability.csv", csv);
  write_file_atomically(dir / "onset.csv", onsets);

  // Growth rate against the first parameter, one curve per value of the others.
  const auto& x = sweep.parameters.front().path;
  double lo = INFINITY, hi = -INFINITY;
  for (const auto& p : map.points) {
    lo = std::min(lo, p.values.front());
    hi = std::max(hi, p.values.front());
  }
  const bool log_x = lo > 0 && hi / lo > 50;
  std::string data, series;
  for (std::size_t k = 0; k < map.curves.size(); ++k) {
    std::vector<std::vector<double>> rows;
    for (std::size_t i : map.curves[k].points)
      if (map.points[i].solved)
        rows.push_back({map.points[i].values.front(), map.points[i].result.growth_rate});
    if (rows.empty()) continue;
    std::string title = "growth rate";
    for (std::size_t j = 0; j < map.curves[k].values.size(); ++j)
      title += fmt::format(
          "{} {}", j ? "," : ":",
          parameter_label(sweep.parameters[j + 1].path, map.units).value(map.curves[k].values[j]));
    data += gnuplot_datablock(fmt::format("C{}", k), rows);
    series +=
        fmt::format("{}$C{} using 1:2 with linespoints lw 1.5 pt 7 ps 0.8 title {} noenhanced",
                    series.empty() ? "" : ", ", k, gnuplot_quote(title));
  }
  remove_pictures(dir / "growth_rate");  // an earlier run's must not pass for this one's
  if (pictures && !series.empty()) {
    std::string body = data;
    body += fmt::format(
        "set title {} noenhanced\nset xlabel {} noenhanced\nset ylabel 'largest Re(lambda) (1/s)'\n"
        "set grid\nset key outside right\nset xzeroaxis lt -1 lw 1\n",
        gnuplot_quote(sweep.title + ": stability of the steady rub"),
        gnuplot_quote(parameter_label(x, map.units).axis()));
    if (log_x) body += "set logscale x\nset format x '%g'\n";
    body += "plot " + series + "\n";
    try {
      render_gnuplot(body, dir / "growth_rate");
    } catch (const std::exception&) {
      // Pictures are a convenience: the tables above are the result (summary says so).
      curves.push_back({{"picture_error", "gnuplot failed"}});
    }
  }
  nlohmann::json summary = {{"title", sweep.title},
                            {"sweep", sweep.path},
                            {"parameter", x},
                            {"points", map.points.size()},
                            {"curves", curves}};
  if (!pictures) summary["pictures"] = "not drawn: pictures were not asked for (--no-pictures)";
  write_file_atomically(dir / "summary.json", summary.dump(2) + "\n");
}

}  // namespace rubdyn
