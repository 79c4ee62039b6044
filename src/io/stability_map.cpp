#include "rubdyn/io/stability_map.hpp"

#include <fmt/format.h>
#include <algorithm>
#include <cmath>
#include <filesystem>
#include <map>
#include <nlohmann/json.hpp>

#include "rubdyn/core/error.hpp"
#include "rubdyn/io/atomic_file.hpp"
#include "rubdyn/io/gnuplot.hpp"
#include "rubdyn/io/sweep_studies.hpp"
#include "rubdyn/io/sweep_table.hpp"
#include "rubdyn/study/run.hpp"

namespace rubdyn {
namespace {

namespace fs = std::filesystem;

// The study of one grid row (a case, or a bisection point between two).
Study study_at(const SweepDefinition& sweep, const SweepInputs& inputs,
               const std::vector<double>& row) {
  SweepDefinition one = sweep;
  one.cases = {row};
  return std::move(sweep_case_studies(one, inputs).front());
}

// The steady rub of `study` and its stability: from `guess` if given, else by continuation in
// the unbalance, else from the study's own transient once it has settled.
StabilityPoint solve(const Study& study, const Vector* guess) {
  StabilityPoint p;
  const double t_end = study.transient.duration;
  p.speed = study.speed.speed(0);
  if (study.speed.speed(t_end) != p.speed || study.speed.acceleration(0) != 0) {
    p.message = "the speed is not constant: a steady rub needs a constant speed";
    return p;
  }
  const StudySystem built = build(study);
  std::string why;
  auto attempt = [&](const Vector* g) {
    try {
      p.result = rub_stability(*built.linear, study.loads, built.interactions, p.speed, g);
      p.solved = true;
    } catch (const ModelError& e) {  // no steady rub from here
      why = e.what();
    } catch (const SolverError& e) {  // the eigenvalue solve failed
      why = e.what();
    }
    return p.solved;
  };
  if (guess != nullptr && attempt(guess)) return p;
  if (attempt(nullptr)) return p;
  TransientResult t;
  try {
    t = run(built, study.transient);
  } catch (const std::exception& e) {
    p.message = why + fmt::format("; its transient failed ({})", e.what());
    return p;
  }
  if (t.status == TransientResult::Status::Completed) {
    const Vector settled = to_rotor_frame(t.final_state.q, study.speed.angle(t.final_state.time));
    if (attempt(&settled)) return p;
  } else {
    why += fmt::format("; its transient did not complete ({})", t.message);
  }
  p.message = why;
  return p;
}

double midpoint(double a, double b) { return a > 0 && b > 0 ? std::sqrt(a * b) : 0.5 * (a + b); }

}  // namespace

StabilityMap stability_map(const SweepDefinition& sweep,
                           const std::function<void(std::size_t, std::size_t)>& progress) {
  if (sweep.design == SweepDefinition::Design::MonteCarlo)
    throw InputError({sweep.path, 0, 0}, "",
                     "a stability map needs a grid or zipped values, not Monte Carlo draws");
  // Zipped values of several parameters would make every case a curve of its own.
  if (sweep.design == SweepDefinition::Design::Zip && sweep.parameters.size() > 1)
    throw InputError(sweep.parameters[1].where, "",
                     "a stability map of several parameters needs combine = \"grid\": the first "
                     "parameter is the axis, the others pick the curves");
  const SweepInputs inputs = read_sweep_inputs(sweep);
  const std::vector<Study> studies = sweep_case_studies(sweep, inputs);  // all checked first
  StabilityMap map;
  std::map<std::vector<double>, std::size_t> curve_of;
  for (std::size_t c = 0; c < sweep.cases.size(); ++c) {
    StabilityPoint p;
    p.case_id = c;
    p.values = sweep.cases[c];
    map.points.push_back(p);
    const std::vector<double> rest(p.values.begin() + 1, p.values.end());
    auto [it, added] = curve_of.emplace(rest, map.curves.size());
    if (added) {
      map.curves.emplace_back();
      map.curves.back().values = rest;
    }
    map.curves[it->second].points.push_back(c);
  }
  std::size_t done = 0;
  for (StabilityCurve& curve : map.curves) {
    std::sort(curve.points.begin(), curve.points.end(), [&](std::size_t a, std::size_t b) {
      return map.points[a].values.front() < map.points[b].values.front();
    });
    std::optional<Vector> last;
    std::optional<std::size_t> previous;  // the last solved point
    for (std::size_t index : curve.points) {
      StabilityPoint& p = map.points[index];
      const StabilityPoint s = solve(studies[index], last ? &*last : nullptr);
      p.solved = s.solved;
      p.message = s.message;
      p.speed = s.speed;
      p.result = s.result;
      if (progress) progress(++done, map.points.size());
      if (!p.solved) continue;
      last = p.result.steady;
      if (!curve.onset && !curve.unstable_from_start) {
        if (!previous && index == curve.points.front() && !p.result.stable())
          curve.unstable_from_start = true;
        if (previous && map.points[*previous].result.stable() && !p.result.stable()) {
          // Bisection between the stable and the unstable grid point, continued from the stable.
          double lo = map.points[*previous].values.front(), hi = p.values.front();
          curve.bracket_low = lo;
          curve.bracket_high = hi;
          Vector from = map.points[*previous].result.steady;
          for (int i = 0; i < 12; ++i) {
            std::vector<double> row = p.values;
            row.front() = midpoint(lo, hi);
            const StabilityPoint m = solve(study_at(sweep, inputs, row), &from);
            if (!m.solved) {
              curve.note =
                  fmt::format("bisection stopped after {} of 12 halvings: no steady rub at {} ({})",
                              i, table_number(row.front()), m.message);
              break;
            }
            if (m.result.stable()) {
              lo = row.front();
              from = m.result.steady;
            } else {
              hi = row.front();
            }
          }
          curve.onset = midpoint(lo, hi);
          curve.refined_low = lo;
          curve.refined_high = hi;
        }
      }
      previous = index;
    }
  }
  return map;
}

void write_stability_outputs(const SweepDefinition& sweep, const StabilityMap& map,
                             const std::string& dir_name) {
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
      title += fmt::format("{} {} = {}", j ? "," : ":", sweep.parameters[j + 1].path,
                           table_number(map.curves[k].values[j]));
    data += gnuplot_datablock(fmt::format("C{}", k), rows);
    series +=
        fmt::format("{}$C{} using 1:2 with linespoints lw 1.5 pt 7 ps 0.8 title {} noenhanced",
                    series.empty() ? "" : ", ", k, gnuplot_quote(title));
  }
  if (!series.empty()) {
    std::string body = data;
    body += fmt::format(
        "set title {} noenhanced\nset xlabel {} noenhanced\nset ylabel 'largest Re(lambda) (1/s)'\n"
        "set grid\nset key outside right\nset xzeroaxis lt -1 lw 1\n",
        gnuplot_quote(sweep.title + ": stability of the steady rub"), gnuplot_quote(x));
    if (log_x) body += "set logscale x\nset format x '%g'\n";
    body += "plot " + series + "\n";
    try {
      render_gnuplot(body, dir / "growth_rate");
    } catch (const std::exception&) {
      // Pictures are a convenience: the tables above are the result (summary says so).
      curves.push_back({{"picture_error", "gnuplot failed"}});
    }
  }
  const nlohmann::json summary = {{"title", sweep.title},
                                  {"sweep", sweep.path},
                                  {"parameter", x},
                                  {"points", map.points.size()},
                                  {"curves", curves}};
  write_file_atomically(dir / "summary.json", summary.dump(2) + "\n");
}

}  // namespace rubdyn
