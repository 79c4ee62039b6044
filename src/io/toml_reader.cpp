#include "io/detail/toml_reader.hpp"

#include <fmt/format.h>
#include <toml++/toml.h>
#include <algorithm>
#include <cerrno>
#include <cmath>
#include <cstring>
#include <filesystem>
#include <fstream>
#include <limits>
#include <sstream>

#include "io/detail/toml_bytes.hpp"

namespace rubdyn {
namespace {

SourceLocation to_location(const toml::source_region& region, const std::string& file) {
  return {file, static_cast<int>(region.begin.line), static_cast<int>(region.begin.column)};
}

// The node's TOML type with its article: "a string", "an integer", "an array".
std::string type_name(const toml::node& node) {
  std::ostringstream s;
  s << node.type();
  const std::string name = s.str();
  return (std::string_view("aeiou").find(name.front()) == std::string_view::npos ? "a " : "an ") +
         name;
}

std::string describe(Check check) {
  switch (check) {
    case Check::Positive:
      return "a positive number";
    case Check::NonNegative:
      return "a number >= 0";
    case Check::Any:
      break;
  }
  return "a number";
}

// Levenshtein distance: insertions, deletions and substitutions.
std::size_t edit_distance(std::string_view a, std::string_view b) {
  std::vector<std::size_t> row(b.size() + 1);
  for (std::size_t j = 0; j <= b.size(); ++j) row[j] = j;
  for (std::size_t i = 1; i <= a.size(); ++i) {
    std::size_t diagonal = row[0];
    row[0] = i;
    for (std::size_t j = 1; j <= b.size(); ++j) {
      const std::size_t up = row[j];
      row[j] = std::min({row[j] + 1, row[j - 1] + 1, diagonal + (a[i - 1] == b[j - 1] ? 0 : 1)});
      diagonal = up;
    }
  }
  return row[b.size()];
}

// The key a user most likely meant by `unknown`: a known key of this table within a third of its
// length in edits (a typo, a singular for a plural), or the rubdyn name of a term other tools use.
std::string closest_key(std::string_view unknown, const std::set<std::string, std::less<>>& known) {
  static constexpr std::pair<std::string_view, std::string_view> kOtherNames[] = {
      {"bearing", "support"},
      {"bearings", "support"},
      {"spring", "support"},
      {"casing_node", "case_node"},
      {"outer_radius", "outer_diameter"},
      {"inner_radius", "inner_diameter"},
      {"poisson", "nu"},
      {"density", "rho"}};
  for (const auto& [other, ours] : kOtherNames)
    if (unknown == other && known.count(ours) != 0) return std::string(ours);
  std::string best;
  std::size_t best_distance = std::max<std::size_t>(1, unknown.size() / 3) + 1;
  for (const std::string& k : known) {
    const std::size_t d = edit_distance(unknown, k);
    if (d < best_distance) {
      best_distance = d;
      best = k;
    }
  }
  return best;
}

}  // namespace

TomlDocument::TomlDocument(std::unique_ptr<toml::table> root, std::string source_name)
    : root_(std::move(root)), source_name_(std::move(source_name)) {}
TomlDocument::~TomlDocument() = default;
TomlDocument::TomlDocument(TomlDocument&&) noexcept = default;

std::string read_input_file(const std::string& path) {
  // A folder opens as an empty stream: it would read as an empty file.
  std::error_code ec;
  if (std::filesystem::is_directory(path, ec))
    throw InputError({path, 0, 0}, "", "this is a folder, not a file");
  std::ifstream in(path, std::ios::binary);
  if (!in)
    throw InputError({path, 0, 0}, "",
                     fmt::format("cannot open the file: {}", std::strerror(errno)));
  // Input files are small text; a bound keeps a name like /dev/zero from filling the memory.
  constexpr std::size_t kLimit = 64u << 20;
  std::string text;
  char buffer[1 << 16];
  while (in.read(buffer, sizeof buffer) || in.gcount() > 0) {
    text.append(buffer, static_cast<std::size_t>(in.gcount()));
    if (text.size() > kLimit)
      throw InputError({path, 0, 0}, "", "the file is larger than 64 MiB: not an input file");
  }
  if (in.bad()) throw InputError({path, 0, 0}, "", "cannot read the file");
  return text;
}

TomlDocument TomlDocument::from_file(const std::string& path) {
  const std::string text = read_input_file(path);
  TomlDocument document = from_string(text, path);
  // An empty file would be reported as its first missing key.
  if (document.root().empty())
    throw InputError({path, 0, 0}, "",
                     text.find_first_not_of(" \t\r\n") == std::string::npos
                         ? "the file is empty"
                         : "the file holds no keys, only comments");
  return document;
}

TomlDocument TomlDocument::from_string(std::string_view text, std::string source_name) {
  check_toml_bytes(text, source_name);  // before toml++, which some bytes crash
  try {
    auto table = std::make_unique<toml::table>(toml::parse(text, std::string_view(source_name)));
    return TomlDocument(std::move(table), std::move(source_name));
  } catch (const toml::parse_error& e) {
    throw InputError(to_location(e.source(), source_name), "",
                     fmt::format("TOML syntax error: {}", e.description()));
  }
}

TomlDocument TomlDocument::from_table(toml::table table, std::string source_name) {
  return TomlDocument(std::make_unique<toml::table>(std::move(table)), std::move(source_name));
}

TableReader::TableReader(const toml::table& table, std::string context, std::string file)
    : table_(&table), context_(std::move(context)), file_(std::move(file)) {}

TableReader TableReader::root(const TomlDocument& document) {
  return TableReader(document.root(), "", document.source_name());
}

bool TableReader::has(std::string_view key) const { return table_->get(key) != nullptr; }

bool TableReader::is_string(std::string_view key) const {
  const toml::node* n = table_->get(key);
  return n != nullptr && n->is_string();
}

bool TableReader::is_array(std::string_view key) const {
  const toml::node* n = table_->get(key);
  return n != nullptr && n->is_array();
}

const toml::node* TableReader::lookup(std::string_view key) {
  used_.emplace(key);
  return table_->get(key);
}

std::string TableReader::path(std::string_view key) const {
  return context_.empty() ? std::string(key) : fmt::format("{}.{}", context_, key);
}

SourceLocation TableReader::location(std::string_view key) const {
  if (const toml::node* n = table_->get(key)) return to_location(n->source(), file_);
  return location();
}

SourceLocation TableReader::location() const { return to_location(table_->source(), file_); }

void TableReader::fail(std::string_view key, const std::string& message) const {
  throw InputError(location(key), path(key), message);
}

void TableReader::fail_here(const std::string& message) const {
  throw InputError(location(), context_, message);
}

std::optional<double> TableReader::optional_number(std::string_view key, Check check) {
  const toml::node* n = lookup(key);
  if (n == nullptr) return std::nullopt;
  if (!n->is_number())
    fail(key, fmt::format("expected {}, got {}", describe(check), type_name(*n)));
  // toml++ gives no double for an integer it cannot convert exactly (2^53 + 1; found by fuzzing).
  const std::optional<double> read = n->value<double>();
  if (!read)
    fail(key, fmt::format("expected {}, got an integer beyond double precision", describe(check)));
  const double v = *read;
  if (!std::isfinite(v)) fail(key, fmt::format("expected {}, got {}", describe(check), v));
  if ((check == Check::Positive && !(v > 0)) || (check == Check::NonNegative && !(v >= 0)))
    fail(key, fmt::format("expected {}, got {}", describe(check), v));
  return v;
}

double TableReader::number(std::string_view key, Check check) {
  if (!has(key)) fail(key, fmt::format("missing: expected {}", describe(check)));
  return *optional_number(key, check);
}

std::optional<int> TableReader::optional_integer(std::string_view key) {
  const toml::node* n = lookup(key);
  if (n == nullptr) return std::nullopt;
  if (!n->is_integer()) fail(key, fmt::format("expected an integer, got {}", type_name(*n)));
  const auto v = n->value<std::int64_t>().value();
  if (v < std::numeric_limits<int>::min() || v > std::numeric_limits<int>::max())
    fail(key, fmt::format("integer {} is out of range", v));
  return static_cast<int>(v);
}

int TableReader::integer(std::string_view key) {
  if (!has(key)) fail(key, "missing: expected an integer");
  return *optional_integer(key);
}

std::optional<std::string> TableReader::optional_string(std::string_view key) {
  const toml::node* n = lookup(key);
  if (n == nullptr) return std::nullopt;
  if (!n->is_string()) fail(key, fmt::format("expected a string, got {}", type_name(*n)));
  return n->value<std::string>().value();
}

std::optional<bool> TableReader::optional_boolean(std::string_view key) {
  const toml::node* n = lookup(key);
  if (n == nullptr) return std::nullopt;
  if (!n->is_boolean()) fail(key, fmt::format("expected true or false, got {}", type_name(*n)));
  return n->value<bool>().value();
}

std::string TableReader::string(std::string_view key) {
  if (!has(key)) fail(key, "missing: expected a string");
  return *optional_string(key);
}

std::string TableReader::choice(std::string_view key,
                                const std::vector<std::string_view>& options) {
  std::string list;
  for (auto o : options) list += fmt::format("{}\"{}\"", list.empty() ? "" : ", ", o);
  if (!has(key)) fail(key, fmt::format("missing: expected one of {}", list));
  std::string v = string(key);
  for (auto o : options)
    if (v == o) return v;
  fail(key, fmt::format("expected one of {}, got \"{}\"", list, v));
}

std::vector<int> TableReader::integer_list(std::string_view key) {
  const toml::node* n = lookup(key);
  if (n == nullptr) fail(key, "missing: expected an array of integers");
  const toml::array* a = n->as_array();
  if (a == nullptr) fail(key, fmt::format("expected an array of integers, got {}", type_name(*n)));
  std::vector<int> out;
  for (const toml::node& item : *a) {
    if (!item.is_integer())
      throw InputError(to_location(item.source(), file_), path(key),
                       fmt::format("expected an integer, got {}", type_name(item)));
    const auto v = item.value<std::int64_t>().value();
    if (v < std::numeric_limits<int>::min() || v > std::numeric_limits<int>::max())
      throw InputError(to_location(item.source(), file_), path(key),
                       fmt::format("integer {} is out of range", v));
    out.push_back(static_cast<int>(v));
  }
  return out;
}

std::vector<double> TableReader::number_list(std::string_view key, Check check) {
  const toml::node* n = lookup(key);
  if (n == nullptr) fail(key, "missing: expected an array of numbers");
  const toml::array* a = n->as_array();
  if (a == nullptr) fail(key, fmt::format("expected an array of numbers, got {}", type_name(*n)));
  std::vector<double> out;
  for (const toml::node& item : *a) {
    const auto v = item.value<double>();
    const bool ok = item.is_number() && v && std::isfinite(*v) &&
                    !(check == Check::Positive && !(*v > 0)) &&
                    !(check == Check::NonNegative && !(*v >= 0));
    if (!ok)
      throw InputError(to_location(item.source(), file_), path(key),
                       fmt::format("expected {} in the array", describe(check)));
    out.push_back(*v);
  }
  return out;
}

std::vector<std::vector<double>> TableReader::number_rows(std::string_view key, std::size_t rows,
                                                          std::size_t columns) {
  const std::string expected =
      fmt::format("expected {} rows of {} numbers, [[...], [...], ...]", rows, columns);
  const toml::node* n = lookup(key);
  if (n == nullptr) fail(key, "missing: " + expected);
  const toml::array* a = n->as_array();
  if (a == nullptr || a->size() != rows)
    fail(key, fmt::format("{}, got {}", expected,
                          a ? fmt::format("{} rows", a->size()) : std::string(type_name(*n))));
  std::vector<std::vector<double>> out;
  for (const toml::node& row : *a) {
    const toml::array* r = row.as_array();
    if (r == nullptr || r->size() != columns)
      throw InputError(
          to_location(row.source(), file_), path(key),
          fmt::format("{}: row {} is not {} numbers", expected, out.size() + 1, columns));
    std::vector<double> values;
    for (const toml::node& item : *r) {
      const auto v = item.value<double>();
      if (!item.is_number() || !v || !std::isfinite(*v))
        throw InputError(to_location(item.source(), file_), path(key),
                         fmt::format("{}: row {} holds something that is not a finite number",
                                     expected, out.size() + 1));
      values.push_back(*v);
    }
    out.push_back(std::move(values));
  }
  return out;
}

std::vector<std::string> TableReader::string_list(std::string_view key) {
  const toml::node* n = lookup(key);
  if (n == nullptr) fail(key, "missing: expected an array of strings");
  const toml::array* a = n->as_array();
  if (a == nullptr) fail(key, fmt::format("expected an array of strings, got {}", type_name(*n)));
  std::vector<std::string> out;
  for (const toml::node& item : *a) {
    const auto v = item.value<std::string>();
    if (!item.is_string() || !v)
      throw InputError(to_location(item.source(), file_), path(key),
                       "expected strings in the array");
    out.push_back(*v);
  }
  return out;
}

std::optional<TableReader> TableReader::optional_table(std::string_view key) {
  const toml::node* n = lookup(key);
  if (n == nullptr) return std::nullopt;
  const toml::table* t = n->as_table();
  if (t == nullptr) fail(key, fmt::format("expected a table, got {}", type_name(*n)));
  return TableReader(*t, path(key), file_);
}

TableReader TableReader::table(std::string_view key) {
  if (!has(key)) fail(key, "missing: expected a table");
  return *optional_table(key);
}

std::vector<TableReader> TableReader::table_array(std::string_view key) {
  const toml::node* n = lookup(key);
  std::vector<TableReader> out;
  if (n == nullptr) return out;
  const toml::array* a = n->as_array();
  // An empty array (`key = []`) is an array of no tables.
  if (a == nullptr || (!a->empty() && !a->is_array_of_tables()))
    fail(key, fmt::format("expected an array of tables ([[{}]]), got {}", key, type_name(*n)));
  std::size_t i = 0;
  for (const toml::node& item : *a)
    out.emplace_back(*item.as_table(), fmt::format("{}[{}]", path(key), ++i), file_);
  return out;
}

void TableReader::finish() const {
  for (auto&& [key, value] : *table_) {
    if (used_.count(key.str()) == 0) {
      const std::string guess = closest_key(key.str(), used_);
      throw InputError(
          to_location(key.source(), file_), path(key.str()),
          guess.empty() ? std::string("unknown key (see docs/input.md for the keys of this table)")
                        : fmt::format("unknown key; did you mean '{}'? (see docs/input.md for "
                                      "the keys of this table)",
                                      guess));
    }
  }
}

}  // namespace rubdyn
