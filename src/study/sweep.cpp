#include "rubdyn/study/sweep.hpp"

#include <fmt/format.h>
#include <chrono>
#include <limits>
#include <mutex>

#include "rubdyn/study/case_runner.hpp"
#include "rubdyn/study/run.hpp"
#include "rubdyn/study/study_parameters.hpp"

namespace rubdyn {

std::string_view to_string(SweepDefinition::Design design) {
  switch (design) {
    case SweepDefinition::Design::Grid:
      return "grid";
    case SweepDefinition::Design::Zip:
      return "zip";
    case SweepDefinition::Design::MonteCarlo:
      break;
  }
  return "monte_carlo";
}

CaseStudy vary_study(Study base, std::vector<std::string> paths) {
  for (const std::string& p : paths) study_value(base, p);  // every path names a number: now
  return [base = std::move(base), paths = std::move(paths)](const std::vector<double>& values) {
    if (values.size() != paths.size())
      throw InputError({}, "",
                       fmt::format("expected {} values (one per parameter), got {}", paths.size(),
                                   values.size()));
    Study s = base;
    for (std::size_t k = 0; k < paths.size(); ++k) set_study_value(s, paths[k], values[k]);
    return s;
  };
}

void check_cases(const SweepDefinition& sweep) {
  const SourceLocation where{sweep.path, 0, 0};
  if (sweep.parameters.empty()) throw InputError(where, "", "a sweep needs at least one parameter");
  if (sweep.cases.empty()) throw InputError(where, "", "a sweep needs at least one case");
  if (sweep.cases.size() > kMaxSweepCases)
    throw InputError(where, "", fmt::format("more than {} cases", kMaxSweepCases));
  for (std::size_t c = 0; c < sweep.cases.size(); ++c)
    if (sweep.cases[c].size() != sweep.parameters.size())
      throw InputError(where, "",
                       fmt::format("case {} has {} values for {} parameters", c,
                                   sweep.cases[c].size(), sweep.parameters.size()));
}

std::vector<std::string> parameter_paths(const SweepDefinition& sweep) {
  std::vector<std::string> out;
  for (const SweepParameter& p : sweep.parameters) out.push_back(p.path);
  return out;
}

std::vector<Study> case_studies(const SweepDefinition& sweep, const CaseStudy& study_of) {
  check_cases(sweep);
  std::vector<Study> out;
  out.reserve(sweep.cases.size());
  for (std::size_t c = 0; c < sweep.cases.size(); ++c) {
    try {
      out.push_back(study_of(sweep.cases[c]));
    } catch (const InputError& e) {
      // An error about one parameter's number points at that parameter, as the file reader's do.
      for (std::size_t k = 0; k < sweep.parameters.size(); ++k)
        if (e.where().file.empty() && e.key() == sweep.parameters[k].path)
          throw InputError(sweep.parameters[k].where, "",
                           fmt::format("parameter \"{}\" (case {}, value {}): {}",
                                       sweep.parameters[k].path, c, sweep.cases[c][k], e.detail()));
      throw;
    }
  }
  return out;
}

std::string metric_unit(const MetricColumn& column, UnitSystem system) {
  const UnitNames u = unit_names(system);
  switch (column.quantity) {
    case MetricColumn::Quantity::Length:
      return u.length;
    case MetricColumn::Quantity::Force:
      return u.force;
    case MetricColumn::Quantity::Moment:
      return u.moment;
    case MetricColumn::Quantity::Work:
      return u.force + "*" + u.length;
    case MetricColumn::Quantity::Time:
      return "s";
    case MetricColumn::Quantity::Count:
    case MetricColumn::Quantity::Ratio:
      break;
  }
  return "";
}

int metric_index(std::string_view name) {
  for (std::size_t i = 0; i < kMetricColumns.size(); ++i)
    if (kMetricColumns[i].name == name) return static_cast<int>(i);
  return -1;
}

std::vector<double> metric_values(const TransientMetrics& m) {
  return {m.max_radial_displacement,
          static_cast<double>(m.max_radial_node),
          m.time_of_max_radial,
          m.max_contact_force,
          m.max_penetration,
          m.rub_work,
          m.contact_share,
          m.final_time,
          static_cast<double>(m.steps),
          static_cast<double>(m.newton_iterations),
          m.wall_time,
          m.max_support_force,
          static_cast<double>(m.max_support_force_node),
          m.time_of_max_support_force,
          m.max_support_axial_force,
          m.max_support_moment};
}

std::optional<SweepRecord> run_case(std::size_t id, const std::vector<double>& values,
                                    const Study& study, const std::function<bool()>& stop,
                                    const std::function<void(const TransientResult&)>& result) {
  SweepRecord record;
  record.id = id;
  record.values = values;
  const auto start = std::chrono::steady_clock::now();
  try {
    RunControl control;
    control.progress = [&](double) { return !(stop && stop()); };
    const TransientResult r = run(study, control);
    if (r.status == TransientResult::Status::Interrupted) return std::nullopt;
    record.status = std::string(to_string(r.status));
    record.message = r.message;
    record.metrics = metric_values(transient_metrics(*study.model, r));
    if (result) result(r);
  } catch (const std::exception& e) {
    if (stop && stop()) return std::nullopt;
    record.status = "failed";
    record.message = e.what();
    record.metrics.assign(kMetricColumns.size(), std::numeric_limits<double>::quiet_NaN());
    record.metrics[static_cast<std::size_t>(metric_index("wall_time"))] =
        std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
  }
  return record;
}

std::vector<SweepRecord> run_sweep(const SweepDefinition& sweep, const CaseStudy& study_of,
                                   const SweepControl& control) {
  const std::vector<Study> studies = case_studies(sweep, study_of);
  std::vector<std::optional<SweepRecord>> records(studies.size());
  run_cases(
      studies.size(), control.threads,
      [&](std::size_t c, const std::function<bool()>& stop) {
        records[c] = run_case(c, sweep.cases[c], studies[c], stop);
        if (!records[c]) return false;
        if (control.recorded) control.recorded(*records[c]);
        return true;
      },
      control.stop);
  std::vector<SweepRecord> out;
  for (auto& r : records)
    if (r) out.push_back(std::move(*r));
  return out;
}

}  // namespace rubdyn
