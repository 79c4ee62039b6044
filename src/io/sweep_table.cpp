#include "rubdyn/io/sweep_table.hpp"

#include <fmt/format.h>
#include <charconv>
#include <cmath>
#include <limits>

#include "rubdyn/core/error.hpp"

namespace rubdyn {
namespace {

// Splits one CSV line into fields ("" quoting, no line breaks inside fields).
std::vector<std::string> split_csv(std::string_view line) {
  std::vector<std::string> fields(1);
  bool quoted = false;
  for (std::size_t i = 0; i < line.size(); ++i) {
    const char c = line[i];
    if (quoted) {
      if (c == '"' && i + 1 < line.size() && line[i + 1] == '"') {
        fields.back() += '"';
        ++i;
      } else if (c == '"') {
        quoted = false;
      } else {
        fields.back() += c;
      }
    } else if (c == '"') {
      quoted = true;
    } else if (c == ',') {
      fields.emplace_back();
    } else {
      fields.back() += c;
    }
  }
  if (quoted) throw InputError({}, "", "an unterminated quoted field");
  return fields;
}

double parse_number(const std::string& field) {
  if (field.empty()) return std::numeric_limits<double>::quiet_NaN();
  double v = 0;
  const auto [end, ec] = std::from_chars(field.data(), field.data() + field.size(), v);
  if (ec != std::errc() || end != field.data() + field.size())
    throw InputError({}, "", fmt::format("\"{}\" is not a number", field));
  return v;
}

}  // namespace

std::string csv_field(std::string_view text) {
  std::string out = "\"";
  for (char c : text) {
    if (c == '"')
      out += "\"\"";
    else if (c == '\n' || c == '\r')
      out += ' ';
    else
      out += c;
  }
  return out + "\"";
}

std::string table_number(double value) {
  return std::isnan(value) ? std::string() : fmt::format("{}", value);
}

std::string sweep_csv_header(const std::vector<std::string>& parameter_paths, UnitSystem units) {
  std::string out = "case";
  for (const auto& p : parameter_paths) out += fmt::format(",{}", p);
  out += ",status";
  for (const auto& c : kMetricColumns) {
    const std::string unit = metric_unit(c, units);
    out += unit.empty() ? fmt::format(",{}", c.name) : fmt::format(",{}_{}", c.name, unit);
  }
  return out + ",message";
}

std::string sweep_column_names(const std::vector<std::string>& parameter_paths) {
  std::string out = "case";
  for (const auto& p : parameter_paths) out += fmt::format(",{}", p);
  out += ",status";
  for (const auto& c : kMetricColumns) out += fmt::format(",{}", c.name);
  return out + ",message";
}

std::string sweep_csv_line(const SweepRecord& r) {
  std::string out = fmt::format("{}", r.id);
  for (double v : r.values) out += fmt::format(",{}", table_number(v));
  out += fmt::format(",{}", r.status);
  for (double v : r.metrics) out += fmt::format(",{}", table_number(v));
  return fmt::format("{},{}", out, csv_field(r.message));
}

SweepRecord parse_sweep_csv_line(std::string_view line, std::size_t parameter_count) {
  const std::vector<std::string> f = split_csv(line);
  const std::size_t expected = 1 + parameter_count + 1 + kMetricColumns.size() + 1;
  if (f.size() != expected)
    throw InputError({}, "", fmt::format("{} fields, expected {}", f.size(), expected));
  SweepRecord r;
  const double id = parse_number(f[0]);
  if (!(id >= 0) || id != std::trunc(id))
    throw InputError({}, "", fmt::format("\"{}\" is not a case id", f[0]));
  r.id = static_cast<std::size_t>(id);
  std::size_t k = 1;
  for (std::size_t p = 0; p < parameter_count; ++p) r.values.push_back(parse_number(f[k++]));
  r.status = f[k++];
  if (r.status != "completed" && r.status != "diverged" && r.status != "failed" &&
      r.status != "interrupted")
    throw InputError({}, "", fmt::format("\"{}\" is not a status", r.status));
  for (std::size_t m = 0; m < kMetricColumns.size(); ++m) r.metrics.push_back(parse_number(f[k++]));
  r.message = f[k];
  return r;
}

}  // namespace rubdyn
