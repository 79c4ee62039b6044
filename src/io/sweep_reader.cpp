#include "rubdyn/io/sweep_reader.hpp"

#include <fmt/format.h>
#include <algorithm>
#include <cctype>
#include <filesystem>
#include <limits>

#include "io/detail/study_overrides.hpp"
#include "io/detail/toml_reader.hpp"
#include "rubdyn/io/sweep_table.hpp"

namespace rubdyn {
namespace {

namespace fs = std::filesystem;

std::vector<double> read_range(TableReader& r) {
  const double from = r.number("from"), to = r.number("to");
  const int count = r.integer("count");
  if (count < 1 || static_cast<std::size_t>(count) > kMaxSweepCases)
    r.fail("count", fmt::format("expected an integer from 1 to {}, got {}", kMaxSweepCases, count));
  const bool log =
      r.optional_string("spacing").has_value() && r.choice("spacing", {"linear", "log"}) == "log";
  if (log && !(from > 0 && to > 0))
    r.fail_here(
        fmt::format("spacing = \"log\" needs from > 0 and to > 0, got {} and {}", from, to));
  r.finish();
  try {
    return spaced_values(from, to, count, log);
  } catch (const InputError& e) {
    r.fail_here(e.detail());  // with the file, line and key of the range
  }
}

Distribution read_distribution(TableReader& d) {
  const std::string kind = d.choice("kind", {"uniform", "normal", "lognormal"});
  Distribution out;
  if (kind == "uniform") {
    out = {Distribution::Kind::Uniform, d.number("min"), d.number("max")};
    if (!(out.b > out.a))
      d.fail("max", fmt::format("expected max > min ({}), got {}", out.a, out.b));
  } else if (kind == "normal") {
    out = {Distribution::Kind::Normal, d.number("mean"), d.number("std", Check::Positive)};
  } else {
    out = {Distribution::Kind::LogNormal, d.number("median", Check::Positive),
           d.number("sigma", Check::Positive)};
  }
  d.finish();
  return out;
}

std::string file_name_for(const std::string& text) {
  std::string out;
  for (char c : text) out += std::isalnum(static_cast<unsigned char>(c)) || c == '-' ? c : '_';
  return out;
}

SweepDefinition read_sweep(TableReader& root, const std::string& path) {
  SweepDefinition s;
  s.path = path;
  s.title = root.optional_string("title").value_or(fs::path(path).stem().string());
  fs::path study = root.string("study");
  if (study.is_relative()) study = fs::path(path).parent_path() / study;
  s.study_path = study.string();
  s.study_where = root.location("study");

  std::optional<TableReader> mc = root.optional_table("monte_carlo");
  if (mc) {
    if (root.has("combine"))
      root.fail("combine", "a Monte Carlo sweep draws its cases: leave out 'combine'");
    s.design = SweepDefinition::Design::MonteCarlo;
    s.samples = mc->integer("samples");
    if (s.samples < 1 || static_cast<std::size_t>(s.samples) > kMaxSweepCases)
      mc->fail("samples",
               fmt::format("expected an integer from 1 to {}, got {}", kMaxSweepCases, s.samples));
    const int seed = mc->integer("seed");
    if (seed < 0) mc->fail("seed", fmt::format("expected an integer >= 0, got {}", seed));
    s.seed = static_cast<std::uint64_t>(seed);
    mc->finish();
  } else if (root.has("combine")) {
    s.design = root.choice("combine", {"grid", "zip"}) == "zip" ? SweepDefinition::Design::Zip
                                                                : SweepDefinition::Design::Grid;
  }

  std::vector<TableReader> tables = root.table_array("parameter");
  if (tables.empty()) root.fail("parameter", "missing: expected at least one [[parameter]]");
  std::vector<std::vector<double>> lists;
  std::vector<Distribution> distributions;
  std::size_t grid_size = 1;
  for (TableReader& t : tables) {
    SweepParameter p;
    p.path = t.string("path");
    p.where = t.location("path");
    try {
      parse_key_path(p.path);
    } catch (const InputError& e) {
      t.fail("path", e.detail());
    }
    for (const SweepParameter& q : s.parameters)
      if (q.path == p.path) t.fail("path", fmt::format("\"{}\" is varied twice", p.path));
    p.min = t.optional_number("min");
    p.max = t.optional_number("max");
    if (p.min && p.max && !(*p.max >= *p.min))
      t.fail("max", fmt::format("expected max >= min ({}), got {}", *p.min, *p.max));
    if (mc) {
      for (const char* key : {"values", "range"})
        if (t.has(key))
          t.fail(key, "a Monte Carlo sweep draws its values: give 'distribution' only");
      std::optional<TableReader> d = t.optional_table("distribution");
      if (!d) t.fail("distribution", "missing: expected a table {kind = ..., ...}");
      distributions.push_back(read_distribution(*d));
    } else {
      if (t.has("distribution"))
        t.fail("distribution", "a distribution needs a [monte_carlo] table (samples, seed)");
      const bool values = t.has("values"), range = t.has("range");
      if (values == range) t.fail_here("give 'values' (a list) or 'range' (a table), exactly one");
      std::vector<double> list;
      if (values) {
        list = t.number_list("values");
        if (list.empty()) t.fail("values", "expected at least one value");
      } else {
        TableReader r = t.table("range");
        list = read_range(r);
      }
      if (s.design == SweepDefinition::Design::Zip && !lists.empty() &&
          list.size() != lists.front().size())
        t.fail(values ? "values" : "range",
               fmt::format("combine = \"zip\" needs lists of one length: {} values here, {} in "
                           "parameter[1]",
                           list.size(), lists.front().size()));
      grid_size *= list.size();
      if (s.design == SweepDefinition::Design::Grid && grid_size > kMaxSweepCases)
        t.fail_here(fmt::format("the grid has more than {} cases", kMaxSweepCases));
      lists.push_back(std::move(list));
    }
    t.finish();
    s.parameters.push_back(std::move(p));
  }
  s.cases = mc ? monte_carlo_cases(distributions, s.samples, s.seed)
            : s.design == SweepDefinition::Design::Zip ? zip_cases(lists)
                                                       : grid_cases(lists);
  for (std::size_t c = 0; c < s.cases.size(); ++c)
    for (std::size_t k = 0; k < s.parameters.size(); ++k) {
      const SweepParameter& p = s.parameters[k];
      const double v = s.cases[c][k];
      if ((p.min && v < *p.min) || (p.max && v > *p.max))
        throw InputError(
            p.where, fmt::format("parameter[{}]", k + 1),
            fmt::format("case {}: \"{}\" = {} is outside its bounds [{}, {}]{}", c, p.path, v,
                        p.min ? fmt::format("{}", *p.min) : "-inf",
                        p.max ? fmt::format("{}", *p.max) : "inf",
                        mc ? " (drawn; narrow the distribution or widen the bounds)" : ""));
    }

  if (auto o = root.optional_table("output")) {
    if (o->has("keep_histories"))
      for (int id : o->integer_list("keep_histories")) {
        if (id < 0 || static_cast<std::size_t>(id) >= s.cases.size())
          o->fail("keep_histories",
                  fmt::format("case {} does not exist (cases 0 to {})", id, s.cases.size() - 1));
        const auto c = static_cast<std::size_t>(id);
        if (std::find(s.keep_histories.begin(), s.keep_histories.end(), c) !=
            s.keep_histories.end())
          o->fail("keep_histories", fmt::format("case {} is listed twice", id));
        s.keep_histories.push_back(c);
      }
    o->finish();
  }

  auto parameter_index = [&](TableReader& t, std::string_view key) {
    const std::string name = t.string(key);
    for (std::size_t k = 0; k < s.parameters.size(); ++k)
      if (s.parameters[k].path == name) return k;
    std::string list;
    for (const auto& p : s.parameters)
      list += fmt::format("{}\"{}\"", list.empty() ? "" : ", ", p.path);
    t.fail(key, fmt::format("\"{}\" is not a parameter of the sweep ({})", name, list));
  };
  for (TableReader& t : root.table_array("plot")) {
    SweepPlot p;
    const std::size_t x = parameter_index(t, "x");
    p.x = s.parameters[x].path;
    p.y = t.string("y");
    if (metric_index(p.y) < 0) {
      std::string list;
      for (const auto& c : kMetricColumns)
        list += fmt::format("{}{}", list.empty() ? "" : ", ", c.name);
      t.fail("y", fmt::format("\"{}\" is not a metric (one of {})", p.y, list));
    }
    if (t.has("curves")) {
      const std::size_t c = parameter_index(t, "curves");
      if (c == x) t.fail("curves", "the curves' parameter must differ from x");
      p.curves = s.parameters[c].path;
    }
    p.log_x = t.optional_boolean("log_x").value_or(false);
    p.log_y = t.optional_boolean("log_y").value_or(false);
    if (p.log_x)
      for (const auto& row : s.cases)
        if (!(row[x] > 0))
          t.fail("log_x", fmt::format("\"{}\" takes the value {}: a log axis needs values > 0", p.x,
                                      row[x]));
    p.name = t.optional_string("name").value_or(file_name_for(p.y + "-vs-" + p.x));
    if (p.name.empty() || p.name != file_name_for(p.name))
      t.fail("name", fmt::format("\"{}\": use letters, digits, '_' and '-' only", p.name));
    for (const SweepPlot& q : s.plots)
      if (q.name == p.name)
        t.fail("name", fmt::format("two plots are named \"{}\" (give one a 'name')", p.name));
    t.finish();
    s.plots.push_back(std::move(p));
  }
  root.finish();
  return s;
}

}  // namespace

SweepDefinition read_sweep_file(const std::string& path) {
  const TomlDocument doc = TomlDocument::from_file(path);
  TableReader root = TableReader::root(doc);
  return read_sweep(root, path);
}

SweepDefinition read_sweep_string(std::string_view text, std::string source_name) {
  const TomlDocument doc = TomlDocument::from_string(text, source_name);
  TableReader root = TableReader::root(doc);
  return read_sweep(root, doc.source_name());
}

bool is_sweep_file(const std::string& path) {
  const TomlDocument doc = TomlDocument::from_file(path);
  const TableReader root = TableReader::root(doc);
  return root.is_string("study") && root.has("parameter");
}

}  // namespace rubdyn
