#include "io/detail/toml_bytes.hpp"

#include <fmt/format.h>
#include <cstdint>

#include "rubdyn/core/error.hpp"

namespace rubdyn {
namespace {

// The length of the UTF-8 sequence at text[i] (1 to 4), or 0 if it is not valid UTF-8:
// truncated, overlong, a surrogate or beyond U+10FFFF.
std::size_t utf8_length(std::string_view text, std::size_t i) {
  const auto byte = [&](std::size_t k) {
    return i + k < text.size() ? static_cast<unsigned char>(text[i + k]) : 0u;
  };
  const unsigned b0 = byte(0);
  if (b0 < 0x80) return 1;
  const auto continuation = [&](std::size_t k) { return (byte(k) & 0xC0u) == 0x80u; };
  if (b0 >= 0xC2 && b0 <= 0xDF) return continuation(1) ? 2 : 0;
  if (b0 >= 0xE0 && b0 <= 0xEF) {
    const unsigned b1 = byte(1);
    if (!continuation(1) || !continuation(2)) return 0;
    if ((b0 == 0xE0 && b1 < 0xA0) || (b0 == 0xED && b1 > 0x9F)) return 0;  // overlong, surrogate
    return 3;
  }
  if (b0 >= 0xF0 && b0 <= 0xF4) {
    const unsigned b1 = byte(1);
    if (!continuation(1) || !continuation(2) || !continuation(3)) return 0;
    if ((b0 == 0xF0 && b1 < 0x90) || (b0 == 0xF4 && b1 > 0x8F)) return 0;  // overlong, > U+10FFFF
    return 4;
  }
  return 0;
}

// The code point of the valid UTF-8 sequence at text[i].
char32_t code_point(std::string_view text, std::size_t i, std::size_t length) {
  const auto byte = [&](std::size_t k) { return static_cast<unsigned char>(text[i + k]); };
  if (length == 1) return byte(0);
  char32_t c = byte(0) & (0xFFu >> (length + 1));
  for (std::size_t k = 1; k < length; ++k) c = (c << 6) | (byte(k) & 0x3Fu);
  return c;
}

// toml++ 3.3's test for non-ASCII whitespace reaches __builtin_unreachable for these code points
// (gaps in its generated table; found by fuzzing).
bool breaks_whitespace_test(char32_t c) {
  if (c == 0xA0 || c == 0x3000 || c == 0xFEFF) return false;
  return (c > 0xA0 && c < 0x49A) || (c >= 0x2C5E && c < 0x3058) || (c >= 0xFB26 && c < 0xFEFF);
}

// The non-ASCII code points toml++ 3.3 counts as horizontal whitespace.
bool is_non_ascii_whitespace(char32_t c) {
  return c == 0xA0 || c == 0x1680 || c == 0x180E || (c >= 0x2000 && c <= 0x200B) || c == 0x202F ||
         c == 0x205F || c == 0x2060 || c == 0x3000 || c == 0xFEFF;
}

enum class State { Normal, Comment, Basic, Literal, MultiBasic, MultiLiteral };

bool is_bare_key_character(char c) {
  return (c >= 'A' && c <= 'Z') || (c >= 'a' && c <= 'z') || (c >= '0' && c <= '9') || c == '_' ||
         c == '-';
}

bool is_digit(char c) { return c >= '0' && c <= '9'; }

// The characters that end a bare value (a number, boolean or date) for toml++.
bool ends_bare_value(char c) {
  return c == ' ' || c == '\t' || c == '\r' || c == '\n' || c == ']' || c == '}' || c == ',' ||
         c == '#';
}

// True for the 10 characters of a date, YYYY-MM-DD (any digits).
bool date_shaped(std::string_view t) {
  if (t.size() != 10) return false;
  for (std::size_t k = 0; k < 10; ++k)
    if ((k == 4 || k == 7) ? t[k] != '-' : !is_digit(t[k])) return false;
  return true;
}

// A bare value starting at text[i] (where a value starts and no string, array or inline table
// does). toml++ scans it to its end looking at each character as if outside a string (a quote
// included), where some non-ASCII letters reach its __builtin_unreachable, and it asserts on two
// malformed date-times. Returns the value's length: all of it is ASCII.
std::size_t check_bare_value(std::string_view text, std::size_t i, int line, int column,
                             const std::string& source_name) {
  const auto fail = [&](std::size_t at, const std::string& message) {
    throw InputError({source_name, line, column + static_cast<int>(at - i)}, "", message);
  };
  std::size_t j = i;
  while (j < text.size() && !ends_bare_value(text[j])) {
    const auto b = static_cast<unsigned char>(text[j]);
    if (b >= 0x80) fail(j, "a non-ASCII character in a value (quote text: \"...\")");
    if (b < 0x20 || b == 0x7F) fail(j, fmt::format("control character U+{:04X}", b));
    ++j;
  }
  const std::string_view token = text.substr(i, j - i);
  // "YYYY-MM-DDT" must go on with a digit (toml++ asserts it does: found by fuzzing).
  if (token.size() > 10 && date_shaped(token.substr(0, 10)) &&
      (token[10] == 'T' || token[10] == 't') && !(token.size() > 11 && is_digit(token[11])))
    fail(i + 10, "expected the time (a digit) after the date's 'T'");
  // "YYYY-MM-DD D" then the value's end: toml++ asserts there is more (found by fuzzing).
  std::string digits;
  for (const char ch : token)
    if (ch != '_') digits += ch;
  // (Its test looks at the digit first and the dashes only: "1abc-09-52" counts as a date.)
  const bool date_like =
      digits.size() == 10 && is_digit(digits[0]) && digits[4] == '-' && digits[7] == '-';
  if (date_like && j + 1 < text.size() && text[j] == ' ' && is_digit(text[j + 1]) &&
      (j + 2 >= text.size() || ends_bare_value(text[j + 2])))
    fail(j + 1, "a date and a time are written YYYY-MM-DD HH:MM:SS");
  return j - i;
}

// A table header, [name] or [[name]], at text[i]: the first character of the name, after the
// brackets and spaces, must start a key or close the header. toml++ only assumes so (an
// assertion, undefined behaviour in a release build), so anything else is reported here.
void check_header(std::string_view text, std::size_t i, int line, int column,
                  const std::string& source_name) {
  std::size_t j = i + 1;
  if (j < text.size() && text[j] == '[') ++j;
  while (j < text.size() && (text[j] == ' ' || text[j] == '\t')) ++j;
  const char next = j < text.size() ? text[j] : '\n';
  if (is_bare_key_character(next) || next == '"' || next == '\'' || next == ']' || next == '\0')
    return;  // (a NUL is reported as such when it is reached)
  throw InputError({source_name, line, column + static_cast<int>(j - i)}, "",
                   "expected a table name after '[' (letters, digits, '_', '-' or a quoted name)");
}

}  // namespace

void check_toml_bytes(std::string_view text, const std::string& source_name) {
  int line = 1, column = 1;
  const auto fail = [&](const std::string& message) {
    throw InputError({source_name, line, column}, "", message);
  };
  const auto starts = [&](std::size_t i, std::string_view what) {
    return text.substr(i, what.size()) == what;
  };
  State state = State::Normal;
  // Outside strings: the brackets of value arrays and inline tables open, whether only
  // whitespace came before on this line, whether it is a table header, and whether a value
  // (after "=") is being read.
  std::string open;
  bool line_start = true, header = false;
  char previous = '\n';  // the last character outside strings and comments, not a space
  std::size_t i = 0;
  while (i < text.size()) {
    const auto c = static_cast<unsigned char>(text[i]);
    if (c == 0) fail("a NUL byte: this is not a text file");
    if (c == '\n') {
      // A string left open at the end of its line is the parser's error to report.
      if (state == State::Comment || state == State::Basic || state == State::Literal)
        state = State::Normal;
      ++line;
      column = 1;
      line_start = true;
      header = false;
      if (state == State::Normal && open.empty()) previous = '\n';
      ++i;
      continue;
    }
    if ((c < 0x20 && c != '\t' && !(c == '\r' && starts(i + 1, "\n"))) || c == 0x7F)
      fail(fmt::format("control character U+{:04X} (only tab and line breaks are allowed)", c));
    const std::size_t length = utf8_length(text, i);
    if (length == 0) fail("invalid UTF-8 (TOML files are UTF-8 text)");
    if (length > 1 && (state == State::Normal))
      fail(
          "a non-ASCII character outside a string or comment (TOML keys and values are ASCII; "
          "quote the key or the text)");
    std::size_t advance = length;
    switch (state) {
      case State::Normal: {
        const bool space = c == ' ' || c == '\t' || c == '\r';
        const bool in_array = !open.empty() && open.back() == '[';
        if (!header && !space &&
            (previous == '=' || ((previous == '[' || previous == ',') && in_array)) &&
            std::string_view("\"'[{]},#").find(static_cast<char>(c)) == std::string_view::npos) {
          advance = check_bare_value(text, i, line, column, source_name);
          previous = 'v';
          line_start = false;
          break;
        }
        if (c == '[' && line_start && open.empty()) {
          check_header(text, i, line, column, source_name);
          header = true;
        } else if (!header && (c == '[' || c == '{')) {
          open.push_back(static_cast<char>(c));
        } else if (!header && (c == ']' || c == '}') && !open.empty()) {
          // toml++ asserts that no '}' comes where an array's value should (found by fuzzing).
          if (open.back() != (c == ']' ? '[' : '{'))
            fail(fmt::format("unexpected '{}': the innermost bracket open is '{}'",
                             static_cast<char>(c), open.back()));
          open.pop_back();
        }
        if (!space && c != '#') previous = static_cast<char>(c);
        if (!space) line_start = false;
        if (c == '#') state = State::Comment;
        if (starts(i, "\"\"\"")) {
          state = State::MultiBasic;
          advance = 3;
        } else if (starts(i, "'''")) {
          state = State::MultiLiteral;
          advance = 3;
        } else if (c == '"') {
          state = State::Basic;
        } else if (c == '\'') {
          state = State::Literal;
        }
        break;
      }
      case State::Comment:
        break;
      case State::Literal:
        if (c == '\'') {
          state = State::Normal;
          previous = '"';
        }
        break;
      case State::Basic:
      case State::MultiBasic:
        // toml++ tests what follows a backslash for whitespace, which some non-ASCII letters
        // crash (found by fuzzing); escapes are ASCII anyway.
        if (c == '\\' && i + 1 < text.size() && static_cast<unsigned char>(text[i + 1]) >= 0x80) {
          ++column;
          fail("invalid escape: a backslash before a non-ASCII character");
        }
        if (c == '\\') {
          // A backslash before whitespace (a line-ending backslash, or an invalid escape):
          // toml++ tests the characters after it for whitespace up to the first that is not.
          // It goes on past the non-ASCII whitespace it knows (U+FEFF, U+3000, ...) too, mixed
          // with the ASCII one, testing the character after all of it (found by fuzzing).
          std::size_t j = i + 1, n = 0;
          for (;;) {
            while (j < text.size() &&
                   std::string_view(" \t\r\n").find(text[j]) != std::string_view::npos)
              ++j;
            n = j > i + 1 && j < text.size() ? utf8_length(text, j) : 0;
            if (!(n > 1 && is_non_ascii_whitespace(code_point(text, j, n)))) break;
            j += n;
          }
          if (n > 1 && breaks_whitespace_test(code_point(text, j, n)))
            fail(fmt::format(
                "U+{:04X} cannot follow a backslash and whitespace (toml++ cannot read it there): "
                "put another character before it",
                static_cast<std::uint32_t>(code_point(text, j, n))));
        }
        if (c == '\\' && i + 1 < text.size() && text[i + 1] != '\n' && text[i + 1] != '\r')
          advance = 2;
        if (state == State::Basic) {
          if (c == '"') {
            state = State::Normal;
            previous = '"';
          }
          break;
        }
        if (starts(i, "\"\"\"")) {
          state = State::Normal;
          previous = '"';
          advance = 3;
          while (advance < 5 && starts(i + advance, "\"")) ++advance;  // quotes ending the text
        }
        break;
      case State::MultiLiteral:
        if (starts(i, "'''")) {
          state = State::Normal;
          previous = '"';
          advance = 3;
          while (advance < 5 && starts(i + advance, "'")) ++advance;
        }
        break;
    }
    // Advancing over an escaped pair or a delimiter: neither part is a line break, but each
    // part must be checked, so only ASCII pairs are skipped whole.
    if (advance > length) {
      for (std::size_t k = 1; k < advance; ++k) {
        const auto next = static_cast<unsigned char>(i + k < text.size() ? text[i + k] : ' ');
        if (next >= 0x80 || next < 0x20 || next == 0x7F) {
          advance = k;
          break;
        }
      }
    }
    i += advance;
    column += static_cast<int>(advance > length ? advance : 1);
  }
}

}  // namespace rubdyn
