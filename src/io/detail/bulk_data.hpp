// NASTRAN input decks read as cards: the executive and case control sections, and the bulk
// data's cards in free, small and large field format with their continuations merged and
// INCLUDE files followed. Numbers are read by NASTRAN's rules (a real has a decimal point;
// "7.4851-4" is 7.4851e-4). Private to the io library: the importer (nastran_import.cpp) turns
// the cards into a model. Every error is an InputError naming file, line and card.
#pragma once

#include <functional>
#include <map>
#include <optional>
#include <string>
#include <string_view>
#include <vector>

#include "rubdyn/core/error.hpp"
#include "rubdyn/core/types.hpp"

namespace rubdyn::bulk {

/// One bulk-data card: its name and its data fields (NASTRAN's fields 2-9 of the first line,
/// then 2-9 of each continuation), each with the line it came from.
class Card {
 public:
  Card(std::string name, SourceLocation where) : name_(std::move(name)), where_(std::move(where)) {}

  const std::string& name() const { return name_; }
  const SourceLocation& where() const { return where_; }
  void add_field(std::string text, SourceLocation where);
  /// Data fields, 1-based as NASTRAN's field numbers minus one (field 1 is the first after the
  /// name); a field beyond the last one given is blank.
  std::size_t size() const { return fields_.size(); }
  bool blank(std::size_t field) const;
  std::string text(std::size_t field) const;  ///< upper case, trimmed; empty if blank

  /// An integer field; `fallback` when blank (none: the field is required). `what` names the
  /// field in messages ("PID").
  int integer(std::size_t field, std::string_view what,
              std::optional<int> fallback = std::nullopt) const;
  double real(std::size_t field, std::string_view what,
              std::optional<double> fallback = std::nullopt) const;
  /// A real field that may be blank: std::nullopt then.
  std::optional<double> optional_real(std::size_t field, std::string_view what) const;
  /// A field that holds an integer or a real (e.g. CBAR's X1 or G0).
  bool is_integer(std::size_t field) const;
  /// NASTRAN's component list ("123456", "0" for a scalar point): the DOFs 0-5 it names.
  std::vector<int> components(std::size_t field, std::string_view what,
                              bool allow_blank = false) const;

  /// Throws InputError at this field's line, naming the card and field.
  [[noreturn]] void fail(std::size_t field, std::string_view what,
                         const std::string& message) const;
  /// Throws InputError at the card's first line.
  [[noreturn]] void fail(const std::string& message) const;
  /// "GRID 12" (the card name and its first field).
  std::string label() const;

 private:
  SourceLocation field_where(std::size_t field) const;
  std::string name_;
  SourceLocation where_;
  std::vector<std::string> fields_;
  std::vector<SourceLocation> field_where_;
};

/// The grid a card's field names, as a node position (InputError at the field if none).
using GridLookup = std::function<Index(const Card&, std::size_t field, std::string_view what)>;

/// A case control entry ("SPC = 1"), upper case; its subcase (0 above the first SUBCASE).
struct CaseEntry {
  std::string key;
  std::string value;
  int subcase = 0;
  SourceLocation where;
};

struct Deck {
  std::string path;                     ///< the main file
  std::optional<std::string> solution;  ///< SOL's value ("103", "SEMODES"), if given
  std::optional<SourceLocation> solution_where;
  std::vector<CaseEntry> case_control;
  std::vector<Card> cards;         ///< bulk data, in input order
  std::vector<std::string> files;  ///< every file read (the main one first)
};

/// Reads `path` and its INCLUDE files. A file with neither CEND nor BEGIN BULK is all bulk data
/// (a file meant to be INCLUDEd). Throws InputError.
Deck read_deck_file(const std::string& path);
/// The same from text; `source_name` names it in messages, INCLUDE paths are relative to
/// `directory`.
Deck read_deck_string(std::string_view text, const std::string& source_name,
                      const std::string& directory);

/// A NASTRAN real ("1.5", "-.5E-3", "7.4851-4", "1.+5", "2.D3"); std::nullopt if `text` is not
/// one (an integer is not a real).
std::optional<double> parse_real(std::string_view text);
std::optional<long long> parse_integer(std::string_view text);

}  // namespace rubdyn::bulk
