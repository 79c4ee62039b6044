// docs/input.md and the readers agree: every key the model, study and sweep readers accept is
// documented in input.md's key tables, every documented key is read, and every key of the
// committed example files is documented. The readers' keys are found in their source text (the
// string literals passed to TableReader's reading methods and to the readers' own helpers that
// take a key), the documented keys in the first column of input.md's key tables.
#include <gtest/gtest.h>

#include <toml++/toml.h>

#include <algorithm>
#include <cctype>
#include <filesystem>
#include <fstream>
#include <map>
#include <regex>
#include <set>
#include <sstream>
#include <string>
#include <vector>

namespace {

namespace fs = std::filesystem;

const fs::path kSource = RUBDYN_SOURCE_DIR;

std::string read_text(const fs::path& path) {
  std::ifstream in(path, std::ios::binary);
  EXPECT_TRUE(in) << "cannot open " << path;
  std::ostringstream text;
  text << in.rdbuf();
  return text.str();
}

// The one file of this name under include/ or src/, wherever it lives (headers move between the
// public include/ and the private src/).
fs::path source_file(const std::string& name) {
  std::vector<fs::path> found;
  for (const char* top : {"include", "src"})
    for (const auto& entry : fs::recursive_directory_iterator(kSource / top))
      if (entry.is_regular_file() && entry.path().filename() == name) found.push_back(entry.path());
  EXPECT_EQ(found.size(), 1u) << "expected one " << name << " under include/ or src/";
  return found.empty() ? kSource / "src" / name : found.front();
}

// "file:line" of an offset into a file's text.
std::string where(const std::string& file, const std::string& text, std::size_t offset) {
  const auto n = std::count(text.begin(), text.begin() + static_cast<std::ptrdiff_t>(offset), '\n');
  return file + ":" + std::to_string(n + 1);
}

// Blanks out // and /* */ comments (keeping newlines, so line numbers stay), not inside literals.
std::string without_comments(std::string s) {
  for (std::size_t i = 0; i < s.size(); ++i) {
    if (s[i] == '"' || s[i] == '\'') {
      const char quote = s[i];
      for (++i; i < s.size() && s[i] != quote; ++i)
        if (s[i] == '\\') ++i;
    } else if (s.compare(i, 2, "//") == 0) {
      for (; i < s.size() && s[i] != '\n'; ++i) s[i] = ' ';
    } else if (s.compare(i, 2, "/*") == 0) {
      const std::size_t end = std::min(s.find("*/", i + 2) + 2, s.size());
      for (; i < end; ++i)
        if (s[i] != '\n') s[i] = ' ';
    }
  }
  return s;
}

// The arguments of the call whose '(' is at `open`, split at top-level commas.
std::vector<std::string> call_arguments(const std::string& s, std::size_t open) {
  std::vector<std::string> out(1);
  int depth = 0;
  for (std::size_t i = open + 1; i < s.size(); ++i) {
    const char c = s[i];
    if (c == '"' || c == '\'') {
      const std::size_t start = i;
      for (++i; i < s.size() && s[i] != c; ++i)
        if (s[i] == '\\') ++i;
      out.back() += s.substr(start, i - start + 1);
      continue;
    }
    if (c == '(' || c == '{' || c == '[') ++depth;
    if (c == ')' || c == '}' || c == ']') {
      if (depth == 0) break;
      --depth;
    }
    if (c == ',' && depth == 0) {
      out.emplace_back();
      continue;
    }
    out.back() += c;
  }
  return out;
}

std::vector<std::string> string_literals(const std::string& text) {
  static const std::regex literal(R"re("([^"\\]*)")re");
  std::vector<std::string> out;
  for (std::sregex_iterator it(text.begin(), text.end(), literal), end; it != end; ++it)
    out.push_back((*it)[1]);
  return out;
}

std::string trimmed(std::string s) {
  const auto space = [](unsigned char c) { return std::isspace(c) != 0; };
  while (!s.empty() && space(s.back())) s.pop_back();
  std::size_t i = 0;
  while (i < s.size() && space(s[i])) ++i;
  return s.substr(i);
}

// TableReader's methods that read a key, and those that take a key without reading it.
const std::set<std::string> kReadingMethods = {
    "has",
    "is_string",
    "is_array",
    "number",
    "optional_number",
    "integer",
    "optional_integer",
    "string",
    "optional_string",
    "optional_boolean",
    "choice",
    "integer_list",
    "number_list",
    "number_rows",
    "string_list",
    "optional_table",
    "table",
    "table_array",
};
const std::set<std::string> kNonReadingMethods = {
    "fail",      // reports an error at a key
    "location",  // the position of a key, for later errors
    "path",      // the key path of a key, for messages
    "lookup",    // private: the reading methods' own lookup
};

// A key given to a reading method by a variable rather than a literal: what it is, by file.
const std::map<std::pair<std::string, std::string>, std::string> kKeysNotLiteral = {
    {{"model_reader.cpp", "name"}, "the support coefficients k/c + kSupportKeys (read below)"},
    {{"model_reader.cpp", "key"},
     "a helper's key parameter, or a loop over literal keys that are also read by name"},
    {{"study_reader.cpp", "key"}, "a helper's key parameter (its callers' literals are read)"},
    {{"model_reader.cpp", "keys[k]"},
     "a superelement's loop over its literal keys stiffness, mass, damping (also read by name)"},
    {{"sweep_reader.cpp", "key"},
     "a helper's key parameter, or a loop over literal keys that are also read by name"},
};

struct ReaderKey {
  std::string key;
  std::string at;  // file:line
};

// The keys one reader source reads: literals given to TableReader's reading methods and to the
// file's helpers that take (TableReader&, std::string_view key).
std::vector<ReaderKey> keys_read_by(const std::string& file, std::vector<std::string>& errors) {
  const fs::path source = source_file(file);
  const std::string shown = fs::relative(source, kSource).generic_string();
  const std::string text = without_comments(read_text(source));
  std::vector<ReaderKey> out;
  auto add = [&](const std::string& argument, std::size_t at) {
    if (trimmed(argument).empty()) return;  // a call without arguments takes no key
    const std::vector<std::string> literals = string_literals(argument);
    const std::string at_line = where(shown, text, at);
    if (literals.empty() && !kKeysNotLiteral.count({file, trimmed(argument)}))
      errors.push_back(at_line + ": a key read through '" + trimmed(argument) +
                       "', not a literal: add it to kKeysNotLiteral with what it is");
    for (const std::string& key : literals) out.push_back({key, at_line});
  };

  static const std::regex method(R"((?:\.|->)(\w+)\()");
  for (std::sregex_iterator it(text.begin(), text.end(), method), end; it != end; ++it) {
    if (!kReadingMethods.count((*it)[1])) continue;
    const std::size_t open = static_cast<std::size_t>(it->position() + it->length() - 1);
    add(call_arguments(text, open).front(), open);
  }

  // Helpers: functions and lambdas whose first two parameters are a reader and a key.
  static const std::regex helper(
      R"((\w+)\s*(?:=\s*\[[^\]]*\]\s*)?\(\s*(?:const\s+)?TableReader\s*&\s*\w+\s*,\s*std::string_view\s+\w+)");
  std::set<std::string> helpers;
  for (std::sregex_iterator it(text.begin(), text.end(), helper), end; it != end; ++it)
    helpers.insert((*it)[1]);
  for (const std::string& name : helpers) {
    const std::regex call("\\b" + name + "\\(");
    for (std::sregex_iterator it(text.begin(), text.end(), call), end; it != end; ++it) {
      const std::size_t open = static_cast<std::size_t>(it->position() + it->length() - 1);
      const std::vector<std::string> args = call_arguments(text, open);
      if (args.size() < 2 || args[1].find("string_view") != std::string::npos) continue;
      add(args[1], open);
    }
  }

  // The support coefficients: "k" or "c" followed by a suffix of kSupportKeys.
  if (file == "model_reader.cpp") {
    const std::size_t table = text.find("kSupportKeys[] = {");
    const std::size_t table_end = text.find("};", table);
    if (table == std::string::npos || text.find("{'k', 'c'}") == std::string::npos) {
      errors.push_back(
          "model_reader.cpp: the support coefficients (kSupportKeys, {'k', 'c'}) "
          "are not where this test looks for them");
    } else {
      const std::string block = text.substr(table, table_end - table);
      for (const std::string& suffix : string_literals(block))
        for (const char* kind : {"k", "c"})
          out.push_back({kind + suffix, where(shown, text, table)});
    }
  }
  return out;
}

struct DocKey {
  std::string key;
  int line;
};

// input.md's documented keys by top-level section (2: model, 3: study, 4: sweep): the keys in
// the first column of every table whose header's first cell is "key" (or "`[[plot]]` key"), and
// the support coefficients k/c + suffix of the table whose first column is "suffix".
std::map<int, std::vector<DocKey>> documented_keys(std::vector<std::string>& errors) {
  const std::string text = read_text(kSource / "docs/input.md");
  std::vector<std::string> lines;
  for (std::istringstream in(text); std::getline(in, lines.emplace_back());) {
  }
  static const std::regex section(R"(^## (\d+)\.)");
  static const std::regex separator(R"(^\|\s*:?-+)");
  static const std::regex code(R"(`([A-Za-z_][A-Za-z0-9_]*)`)");
  auto first_cell = [](const std::string& row) {
    std::size_t end = 1;
    while (end < row.size() && !(row[end] == '|' && row[end - 1] != '\\')) ++end;
    return trimmed(row.substr(1, end - 1));
  };

  std::map<int, std::vector<DocKey>> out;
  int current = 0;
  bool in_code = false;
  for (std::size_t i = 0; i < lines.size(); ++i) {
    const std::string& line = lines[i];
    if (line.rfind("```", 0) == 0) in_code = !in_code;
    if (in_code) continue;
    std::smatch m;
    if (std::regex_search(line, m, section)) current = std::stoi(m[1]);
    if (line.empty() || line[0] != '|' || i + 1 >= lines.size() ||
        !std::regex_search(lines[i + 1], separator))
      continue;
    const std::string header = first_cell(line);
    const bool keys = header == "key" || header.ends_with(" key");
    const bool suffixes = header == "suffix";
    if (!keys && !suffixes) continue;
    for (i += 2; i < lines.size() && !lines[i].empty() && lines[i][0] == '|'; ++i) {
      const std::string cell = first_cell(lines[i]);
      const int number = static_cast<int>(i) + 1;
      bool any = false;
      for (std::sregex_iterator it(cell.begin(), cell.end(), code), end; it != end; ++it) {
        any = true;
        if (keys) out[current].push_back({(*it)[1], number});
        if (suffixes)
          for (const char* kind : {"k", "c"})
            out[current].push_back({kind + std::string((*it)[1]), number});
      }
      // A row for a family of keys spelt out elsewhere (`k…`, `c…`) names no single key.
      if (!any && cell.find("…") == std::string::npos)
        errors.push_back("docs/input.md:" + std::to_string(number) + ": a key table row '" + cell +
                         "' names no key in backticks");
    }
    --i;
  }
  return out;
}

// Which reader reads which section's keys.
const std::map<std::string, int> kReaderSection = {
    {"model_reader.cpp", 2}, {"study_reader.cpp", 3}, {"sweep_reader.cpp", 4}};

// Keys a file may hold although no key table of their section lists them, with the reason.
// (Section, key) → why.
const std::map<std::pair<int, std::string>, std::string> kNotInKeyTables = {};

std::set<std::string> key_set(const std::vector<DocKey>& keys) {
  std::set<std::string> out;
  for (const DocKey& k : keys) out.insert(k.key);
  return out;
}

bool documented(const std::map<int, std::vector<DocKey>>& docs, int section,
                const std::string& key) {
  const auto it = docs.find(section);
  if (it != docs.end())
    for (const DocKey& k : it->second)
      if (k.key == key) return true;
  return kNotInKeyTables.count({section, key}) > 0;
}

std::string joined(const std::vector<std::string>& lines) {
  std::string out;
  for (const std::string& l : lines) out += "  " + l + "\n";
  return out;
}

TEST(InputDocs, EveryMethodOfTheReaderThatTakesAKeyIsKnownToThisTest) {
  const std::string header = read_text(source_file("toml_reader.hpp"));
  static const std::regex method(R"((\w+)\(std::string_view key\b)");
  std::set<std::string> found;
  for (std::sregex_iterator it(header.begin(), header.end(), method), end; it != end; ++it)
    found.insert((*it)[1]);
  std::vector<std::string> unknown, gone;
  for (const std::string& m : found)
    if (!kReadingMethods.count(m) && !kNonReadingMethods.count(m)) unknown.push_back(m);
  for (const std::string& m : kReadingMethods)
    if (!found.count(m)) gone.push_back(m);
  EXPECT_TRUE(unknown.empty()) << "TableReader methods taking a key that this test does not know "
                                  "(add them to kReadingMethods or kNonReadingMethods):\n"
                               << joined(unknown);
  EXPECT_TRUE(gone.empty()) << "kReadingMethods lists methods TableReader no longer has:\n"
                            << joined(gone);
}

TEST(InputDocs, EveryKeyTheReadersReadIsDocumented) {
  std::vector<std::string> errors;
  const auto docs = documented_keys(errors);
  std::vector<std::string> missing;
  for (const auto& [file, section] : kReaderSection) {
    const std::vector<ReaderKey> keys = keys_read_by(file, errors);
    EXPECT_GT(keys.size(), 10u) << file << ": found too few keys; has the reading code changed?";
    for (const ReaderKey& k : keys)
      if (!documented(docs, section, k.key))
        missing.push_back(k.at + ": '" + k.key + "' is not in a key table of docs/input.md §" +
                          std::to_string(section));
  }
  // The shared helpers read no key of their own.
  for (const ReaderKey& k : keys_read_by("toml_reader.cpp", errors))
    missing.push_back(k.at + ": '" + k.key + "' is read by the shared helpers");
  std::sort(missing.begin(), missing.end());
  missing.erase(std::unique(missing.begin(), missing.end()), missing.end());
  EXPECT_TRUE(errors.empty()) << joined(errors);
  EXPECT_TRUE(missing.empty()) << missing.size() << " key(s) read but not documented:\n"
                               << joined(missing);
}

TEST(InputDocs, EveryDocumentedKeyIsRead) {
  std::vector<std::string> errors;
  const auto docs = documented_keys(errors);
  std::vector<std::string> unread;
  for (const auto& [file, section] : kReaderSection) {
    std::set<std::string> read;
    for (const ReaderKey& k : keys_read_by(file, errors)) read.insert(k.key);
    const auto it = docs.find(section);
    ASSERT_NE(it, docs.end()) << "docs/input.md has no key tables in §" << section;
    EXPECT_GT(key_set(it->second).size(), 10u) << "§" << section << ": too few keys found";
    for (const DocKey& k : it->second)
      if (!read.count(k.key))
        unread.push_back("docs/input.md:" + std::to_string(k.line) + ": '" + k.key + "' (§" +
                         std::to_string(section) + ") is not read by " + file);
  }
  EXPECT_TRUE(errors.empty()) << joined(errors);
  EXPECT_TRUE(unread.empty()) << unread.size() << " documented key(s) no reader reads:\n"
                              << joined(unread);
}

struct FileKey {
  std::string key;
  std::string path;  // the key path in the file, as the readers' messages spell it
};

void collect_keys(const toml::table& table, const std::string& prefix, std::vector<FileKey>& out) {
  for (const auto& [name, value] : table) {
    const std::string key(name.str());
    const std::string path = prefix.empty() ? key : prefix + "." + key;
    out.push_back({key, path});
    if (const toml::table* t = value.as_table()) collect_keys(*t, path, out);
    if (const toml::array* a = value.as_array())
      for (std::size_t i = 0; i < a->size(); ++i)
        if (const toml::table* t = a->get(i)->as_table())
          collect_keys(*t, path + "[" + std::to_string(i + 1) + "]", out);
  }
}

TEST(InputDocs, EveryKeyOfTheExamplesIsDocumented) {
  std::vector<std::string> errors;
  const auto docs = documented_keys(errors);
  std::vector<fs::path> files;
  for (const auto& entry : fs::recursive_directory_iterator(RUBDYN_EXAMPLES_DIR))
    if (entry.is_regular_file() && entry.path().extension() == ".toml")
      files.push_back(entry.path());
  std::sort(files.begin(), files.end());
  EXPECT_GT(files.size(), 20u);
  std::vector<std::string> missing;
  for (const fs::path& file : files) {
    const std::string name = fs::relative(file, kSource).generic_string();
    toml::table root;
    try {
      root = toml::parse_file(file.string());
    } catch (const toml::parse_error& e) {
      ADD_FAILURE() << name << ": " << e.description();
      continue;
    }
    // As the command line tells them apart (is_sweep_file, is_study_file).
    const bool sweep = root["study"].is_string() && root.contains("parameter");
    const bool study = !sweep && (root.contains("model") || root.contains("transient"));
    std::vector<FileKey> keys;
    collect_keys(root, "", keys);
    for (const FileKey& k : keys) {
      // A study's [model] holds a model's keys (or `file`), its [damping] those of a model's.
      const bool model_part = study && k.path != "model.file" &&
                              (k.path.starts_with("model.") || k.path.starts_with("damping."));
      const int section = sweep ? 4 : study && !model_part ? 3 : 2;
      if (!documented(docs, section, k.key))
        missing.push_back(name + ": '" + k.path + "' is not in a key table of docs/input.md §" +
                          std::to_string(section));
    }
  }
  EXPECT_TRUE(errors.empty()) << joined(errors);
  EXPECT_TRUE(missing.empty()) << missing.size() << " key(s) of the examples not documented:\n"
                               << joined(missing);
}

TEST(InputDocs, EveryExceptionIsStillNeeded) {
  std::vector<std::string> errors;
  const auto docs = documented_keys(errors);
  for (const auto& [entry, reason] : kNotInKeyTables) {
    const auto it = docs.find(entry.first);
    EXPECT_FALSE(it != docs.end() && key_set(it->second).count(entry.second))
        << "'" << entry.second << "' is now in a key table of §" << entry.first
        << ": remove it from kNotInKeyTables (" << reason << ")";
  }
}

}  // namespace
