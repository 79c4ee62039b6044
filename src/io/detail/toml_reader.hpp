// Strict reading of TOML tables: every value is checked for type and range, every error names
// file, line, column and key, and keys nobody asked for are errors (finish()).
#pragma once

#include <memory>
#include <optional>
#include <set>
#include <string>
#include <string_view>
#include <vector>

#include "rubdyn/core/error.hpp"

namespace toml {
inline namespace v3 {
class table;
class node;
}  // namespace v3
}  // namespace toml

namespace rubdyn {

/// The whole file; InputError at the file (line 0) if it is a folder or cannot be read.
std::string read_input_file(const std::string& path);

/// Parses a TOML file; syntax errors become InputError with the parser's position.
class TomlDocument {
 public:
  static TomlDocument from_file(const std::string& path);
  static TomlDocument from_string(std::string_view text, std::string source_name);
  /// A document built in code (the Python module's dictionaries): errors name `source_name` and
  /// the key path, without a line.
  static TomlDocument from_table(toml::table table, std::string source_name);
  ~TomlDocument();
  TomlDocument(TomlDocument&&) noexcept;

  const toml::table& root() const { return *root_; }
  /// The parsed tree, to change before it is read (a sweep's parameter overrides). Values
  /// assigned in place keep their source position; new nodes have none.
  toml::table& mutable_root() { return *root_; }
  const std::string& source_name() const { return source_name_; }

 private:
  TomlDocument(std::unique_ptr<toml::table> root, std::string source_name);
  std::unique_ptr<toml::table> root_;
  std::string source_name_;
};

enum class Check { Any, Positive, NonNegative };

class TableReader {
 public:
  /// `context` is the key path of this table ("" at the root, "shaft[2]" for the second shaft).
  TableReader(const toml::table& table, std::string context, std::string file);
  static TableReader root(const TomlDocument& document);

  bool has(std::string_view key) const;

  double number(std::string_view key, Check check = Check::Any);
  std::optional<double> optional_number(std::string_view key, Check check = Check::Any);
  int integer(std::string_view key);
  std::optional<int> optional_integer(std::string_view key);
  std::string string(std::string_view key);
  std::optional<std::string> optional_string(std::string_view key);
  std::optional<bool> optional_boolean(std::string_view key);
  /// A string that must be one of `options`.
  std::string choice(std::string_view key, const std::vector<std::string_view>& options);
  std::vector<int> integer_list(std::string_view key);
  std::vector<double> number_list(std::string_view key, Check check = Check::Any);
  /// An array of `rows` arrays of `columns` numbers each (a matrix by rows).
  std::vector<std::vector<double>> number_rows(std::string_view key, std::size_t rows,
                                               std::size_t columns);
  std::vector<std::string> string_list(std::string_view key);
  std::optional<TableReader> optional_table(std::string_view key);
  TableReader table(std::string_view key);
  /// An array of tables ([[key]]); empty if the key is absent.
  std::vector<TableReader> table_array(std::string_view key);
  /// True if the key holds a string (for values that may be a number or a keyword).
  bool is_string(std::string_view key) const;
  /// True if `key` holds an array (of any items); does not mark the key as used.
  bool is_array(std::string_view key) const;

  /// Throws for the first key that was never read: unknown keys are errors.
  void finish() const;

  [[noreturn]] void fail(std::string_view key, const std::string& message) const;
  /// Error at the table itself (no key).
  [[noreturn]] void fail_here(const std::string& message) const;
  SourceLocation location(std::string_view key) const;
  SourceLocation location() const;
  std::string path(std::string_view key) const;
  const std::string& context() const { return context_; }
  const std::string& file() const { return file_; }

 private:
  const toml::node* lookup(std::string_view key);
  const toml::table* table_;
  std::string context_;
  std::string file_;
  std::set<std::string, std::less<>> used_;
};

}  // namespace rubdyn
