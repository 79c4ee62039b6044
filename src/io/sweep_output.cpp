#include "rubdyn/io/sweep_output.hpp"

#include <fmt/format.h>
#include <algorithm>
#include <cmath>
#include <limits>

#include "io/detail/atomic_file.hpp"
#include "io/detail/gnuplot.hpp"
#include "io/detail/hdf5_writer.hpp"
#include "io/detail/sweep_journal.hpp"
#include "rubdyn/core/error.hpp"

namespace rubdyn {
namespace fs = std::filesystem;
namespace {

std::size_t parameter_position(const SweepDefinition& sweep, const std::string& path) {
  for (std::size_t k = 0; k < sweep.parameters.size(); ++k)
    if (sweep.parameters[k].path == path) return k;
  throw InputError({}, "", fmt::format("\"{}\" is not a parameter of the sweep", path));
}

void plot_one(const fs::path& dir, const SweepOutputContext& context, const SweepPlot& plot,
              const std::map<std::size_t, SweepRecord>& records) {
  const SweepDefinition& sweep = *context.sweep;
  const std::size_t x = parameter_position(sweep, plot.x);
  const int y = metric_index(plot.y);
  const bool grouped = !plot.curves.empty();
  const std::size_t c = grouped ? parameter_position(sweep, plot.curves) : 0;
  // Curves in the order their values first appear in the case table; points sorted by x.
  std::vector<double> curve_values;
  std::map<double, std::vector<std::vector<double>>> done;
  std::vector<std::vector<double>> other;
  for (const auto& [id, r] : records) {
    const double xv = r.values[x], yv = r.metrics[static_cast<std::size_t>(y)];
    if (!std::isfinite(yv) || (plot.log_y && !(yv > 0))) continue;
    if (r.status != "completed") {
      other.push_back({xv, yv});
      continue;
    }
    const double key = grouped ? r.values[c] : 0.0;
    if (std::find(curve_values.begin(), curve_values.end(), key) == curve_values.end())
      curve_values.push_back(key);
    done[key].push_back({xv, yv});
  }
  if (done.empty() && other.empty()) throw std::runtime_error("no case has a value to draw yet");
  const bool lines = sweep.design != SweepDefinition::Design::MonteCarlo;
  std::string data, series;
  for (std::size_t k = 0; k < curve_values.size(); ++k) {
    auto& rows = done[curve_values[k]];
    std::sort(rows.begin(), rows.end());
    const std::string name = fmt::format("C{}", k);
    data += gnuplot_datablock(name, rows);
    const std::string title =
        grouped ? parameter_label(plot.curves, context.units).value(curve_values[k])
                : std::string(kMetricColumns[static_cast<std::size_t>(y)].label);
    series += fmt::format("{}${} using 1:2 with {} lw 1.5 pt 7 ps 0.8 title {} noenhanced",
                          series.empty() ? "" : ", ", name, lines ? "linespoints" : "points",
                          gnuplot_quote(title));
  }
  if (!other.empty()) {
    data += gnuplot_datablock("F", other);
    series += fmt::format(
        "{}$F using 1:2 with points pt 2 ps 1.5 lc rgb 'red' title "
        "'diverged or failed'",
        series.empty() ? "" : ", ");
  }
  // Axes by name and unit; the title keeps the sweep's own words, the metric and key path.
  std::string body = data;
  body += fmt::format(
      "set title {} noenhanced\nset xlabel {} noenhanced\nset ylabel {} noenhanced\nset grid\n"
      "set key outside right noenhanced\n",
      gnuplot_quote(fmt::format("{}: {} vs {}", sweep.title, plot.y, plot.x)),
      gnuplot_quote(parameter_label(plot.x, context.units).axis()),
      gnuplot_quote(metric_label(kMetricColumns[static_cast<std::size_t>(y)], context.units)));
  if (plot.log_x) body += "set logscale x\nset format x '%g'\n";
  if (plot.log_y) body += "set logscale y\nset format y '%g'\n";
  body += "set offsets graph 0.02, graph 0.02, graph 0.05, graph 0.05\nplot " + series + "\n";
  render_gnuplot(body, dir / plot.name);
}

}  // namespace

void write_cases_csv(const fs::path& dir, const SweepOutputContext& context) {
  const SweepDefinition& sweep = *context.sweep;
  std::string out = table_preamble(context.fingerprint, context.units) + "case";
  for (const auto& p : sweep.parameters) out += fmt::format(",{}", p.path);
  out += "\n";
  for (std::size_t c = 0; c < sweep.cases.size(); ++c) {
    out += fmt::format("{}", c);
    for (double v : sweep.cases[c]) out += fmt::format(",{}", table_number(v));
    out += "\n";
  }
  write_file_atomically(dir / "cases.csv", out);
}

void write_results_csv(const fs::path& dir, const SweepOutputContext& context,
                       const std::map<std::size_t, SweepRecord>& records) {
  std::string out = table_preamble(context.fingerprint, context.units) +
                    sweep_csv_header(parameter_paths(*context.sweep), context.units) + "\n";
  for (const auto& [id, r] : records) out += sweep_csv_line(r) + "\n";
  write_file_atomically(dir / "results.csv", out);
}

bool write_results_h5(const fs::path& dir, const SweepOutputContext& context,
                      const std::map<std::size_t, SweepRecord>& records) {
  if (!hdf5_writer_available()) return false;
  const SweepDefinition& sweep = *context.sweep;
  const fs::path file = dir / "results.h5";
  const auto rows = static_cast<Index>(records.size());
  const auto np = static_cast<Index>(sweep.parameters.size());
  std::vector<double> ids;
  std::vector<std::string> status, message;
  Matrix parameters(rows, np);
  Matrix metrics(rows, static_cast<Index>(kMetricColumns.size()));
  Index row = 0;
  for (const auto& [id, r] : records) {
    ids.push_back(static_cast<double>(id));
    status.push_back(r.status);
    message.push_back(r.message);
    for (Index k = 0; k < np; ++k) parameters(row, k) = r.values[static_cast<std::size_t>(k)];
    for (std::size_t m = 0; m < kMetricColumns.size(); ++m)
      metrics(row, static_cast<Index>(m)) = r.metrics[m];
    ++row;
  }
  {
    Hdf5Writer h5(file);  // written only by commit(), atomically
    h5.attribute("/", "title", sweep.title);
    h5.attribute("/", "sweep", sweep.path);
    h5.attribute("/", "study", sweep.study_path);
    h5.attribute("/", "design", std::string(to_string(sweep.design)));
    h5.attribute("/", "fingerprint", context.fingerprint);
    h5.attribute("/", "unit_system", std::string(to_string(context.units)));
    h5.vector("/case", ids, "id");
    std::string paths;
    for (const auto& p : sweep.parameters)
      paths += fmt::format("{}{}", paths.empty() ? "" : ",", p.path);
    h5.matrix("/parameters", parameters, "the study's units", paths);
    h5.strings("/status", status);
    h5.strings("/message", message);
    for (std::size_t m = 0; m < kMetricColumns.size(); ++m) {
      const std::string unit = metric_unit(kMetricColumns[m], context.units);
      const std::string path = fmt::format("/metrics/{}", kMetricColumns[m].name);
      h5.matrix(path, metrics.col(static_cast<Index>(m)), unit.empty() ? "1" : unit);
      h5.attribute(path, "meaning", std::string(kMetricColumns[m].meaning));
    }
    h5.commit();
  }
  return true;
}

std::map<std::string, std::string> write_sweep_plots(
    const fs::path& dir, const SweepOutputContext& context,
    const std::map<std::size_t, SweepRecord>& records) {
  std::map<std::string, std::string> errors;
  for (const SweepPlot& plot : context.sweep->plots) {
    remove_pictures(dir / plot.name);
    try {
      plot_one(dir, context, plot, records);
    } catch (const std::exception& e) {
      errors[plot.name] = e.what();
    }
  }
  return errors;
}

nlohmann::json sweep_summary(const SweepOutputContext& context,
                             const std::map<std::size_t, SweepRecord>& records) {
  const SweepDefinition& sweep = *context.sweep;
  std::map<std::string, std::size_t> counts{{"completed", 0}, {"diverged", 0}, {"failed", 0}};
  nlohmann::json problems = nlohmann::json::array();
  for (const auto& [id, r] : records) {
    ++counts[r.status];
    if (r.status != "completed")
      problems.push_back({{"case", id}, {"status", r.status}, {"message", r.message}});
  }
  nlohmann::json units = {{"system", to_string(context.units)}};
  for (const auto& c : kMetricColumns) units[std::string(c.name)] = metric_unit(c, context.units);
  nlohmann::json parameters = nlohmann::json::array();
  for (const auto& p : sweep.parameters) parameters.push_back(p.path);
  return {{"title", sweep.title},
          {"sweep", sweep.path},
          {"study", sweep.study_path},
          {"design", std::string(to_string(sweep.design))},
          {"fingerprint", context.fingerprint},
          {"parameters", parameters},
          {"cases", sweep.cases.size()},
          {"recorded", records.size()},
          {"missing", sweep.cases.size() - records.size()},
          {"completed", counts["completed"]},
          {"diverged", counts["diverged"]},
          {"failed", counts["failed"]},
          {"not_completed", problems},
          {"units", units},
          {"wall_time_s", context.wall_time}};
}

}  // namespace rubdyn
