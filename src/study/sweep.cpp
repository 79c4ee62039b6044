#include "rubdyn/study/sweep.hpp"

#include <fmt/format.h>
#include <algorithm>
#include <cctype>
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

std::string metric_label(const MetricColumn& column, UnitSystem system) {
  const std::string unit = metric_unit(column, system);
  return unit.empty() ? std::string(column.label) : fmt::format("{} ({})", column.label, unit);
}

namespace {

// A key's reader name and unit. Keys are the study's and model's (docs/input.md).
struct KeyName {
  std::string_view key, name;
  enum class Unit {
    None,
    Rpm,
    RadS,
    Hz,
    Deg,
    Time,
    Length,
    Force,
    Stiffness,
    RotStiffness,
    Damping,
    Mass,
    Unbalance,
    Density,
    Pressure,
    PerSecond
  } unit;
};

constexpr KeyName kKeyNames[] = {
    {"rpm", "Speed", KeyName::Unit::Rpm},
    {"rad_s", "Speed", KeyName::Unit::RadS},
    {"clearance", "Clearance", KeyName::Unit::Length},
    {"stiffness", "Stiffness", KeyName::Unit::Stiffness},
    {"friction", "Friction coefficient", KeyName::Unit::None},
    {"radius", "Radius", KeyName::Unit::Length},
    {"coefficient", "Plowing coefficient D", KeyName::Unit::Density},
    {"coefficient_lbm_per_in3", "Plowing coefficient D (lbm/in^3)", KeyName::Unit::None},
    {"g", "Structural loss factor g", KeyName::Unit::None},
    {"zeta", "Modal damping ratio", KeyName::Unit::None},
    {"alpha", "Rayleigh alpha", KeyName::Unit::PerSecond},
    {"beta", "Rayleigh beta", KeyName::Unit::Time},
    {"amount", "Unbalance", KeyName::Unit::Unbalance},
    {"phase_deg", "Phase", KeyName::Unit::Deg},
    {"onset", "Onset", KeyName::Unit::Time},
    {"time_step", "Time step", KeyName::Unit::Time},
    {"duration", "Duration", KeyName::Unit::Time},
    {"displacement_limit", "Displacement limit", KeyName::Unit::Length},
    {"mass", "Mass", KeyName::Unit::Mass},
    {"E", "Young's modulus", KeyName::Unit::Pressure},
    {"rho", "Density", KeyName::Unit::Density},
    {"reference_frequency_hz", "Reference frequency", KeyName::Unit::Hz},
};

std::string unit_text(KeyName::Unit unit, const std::string_view key, UnitSystem system) {
  const UnitNames u = unit_names(system);
  switch (unit) {
    case KeyName::Unit::Rpm:
      return "rpm";
    case KeyName::Unit::RadS:
      return "rad/s";
    case KeyName::Unit::Hz:
      return "Hz";
    case KeyName::Unit::Deg:
      return "deg";
    case KeyName::Unit::Time:
      return "s";
    case KeyName::Unit::PerSecond:
      return "1/s";
    case KeyName::Unit::Length:
      return u.length;
    case KeyName::Unit::Force:
      return u.force;
    case KeyName::Unit::Stiffness:
      return u.stiffness;
    case KeyName::Unit::RotStiffness:
      return u.rotational_stiffness;
    case KeyName::Unit::Damping:
      return key.starts_with("cr") ? u.rotational_damping : u.damping;
    case KeyName::Unit::Mass:
      return u.mass;
    case KeyName::Unit::Unbalance:
      return system == UnitSystem::InLbfS ? "lbf*s^2" : "kg*m";  // mass · length, simplified
    case KeyName::Unit::Density:
      return u.density;
    case KeyName::Unit::Pressure:
      return u.pressure;
    case KeyName::Unit::None:
      break;
  }
  return "";
}

}  // namespace

std::string ParameterLabel::axis() const {
  return unit.empty() ? name : fmt::format("{} ({})", name, unit);
}

std::string ParameterLabel::value(double v) const {
  return unit.empty() ? fmt::format("{} = {:g}", name, v)
                      : fmt::format("{} = {:g} {}", name, v, unit);
}

ParameterLabel parameter_label(std::string_view path, UnitSystem system) {
  // The leaf key, and the indexed tables on the way ("interaction 2", "unbalance 1").
  std::vector<std::string> owners;
  std::string_view leaf = path;
  for (std::size_t start = 0; start <= path.size();) {
    const std::size_t dot = std::min(path.find('.', start), path.size());
    const std::string_view part = path.substr(start, dot - start);
    if (dot == path.size()) {
      leaf = part;
    } else if (const auto open = part.find('['); open != std::string_view::npos) {
      std::string owner(part.substr(0, open));
      std::replace(owner.begin(), owner.end(), '_', ' ');
      owners.push_back(fmt::format("{} {}", owner, part.substr(open + 1, part.size() - open - 2)));
    }
    start = dot + 1;
  }
  std::string name, unit;
  for (const KeyName& k : kKeyNames)
    if (k.key == leaf) {
      name = k.name;
      unit = unit_text(k.unit, leaf, system);
    }
  // Support coefficients: kxx … (stiffness), krx … (rotational), cxx …, crx … (damping).
  if (name.empty() && leaf.size() == 3 && (leaf[0] == 'k' || leaf[0] == 'c')) {
    const bool rotational = leaf[1] == 'r';
    name = fmt::format("{} {}", leaf[0] == 'k' ? "Stiffness" : "Damping", leaf);
    unit = leaf[0] == 'k' ? (rotational ? unit_names(system).rotational_stiffness
                                        : unit_names(system).stiffness)
                          : unit_text(KeyName::Unit::Damping, leaf, system);
  }
  if (name.empty()) {
    name = std::string(leaf);
    std::replace(name.begin(), name.end(), '_', ' ');
    if (!name.empty())
      name[0] = static_cast<char>(std::toupper(static_cast<unsigned char>(name[0])));
  }
  // An interaction's stiffness is its contact's, not a support's.
  if (leaf == "stiffness" && path.starts_with("interaction")) name = "Contact stiffness";
  for (const std::string& owner : owners) name += ", " + owner;
  return {name, unit};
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
