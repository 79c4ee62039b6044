#include "io/detail/toml_bytes.hpp"

#include <fmt/format.h>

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

enum class State { Normal, Comment, Basic, Literal, MultiBasic, MultiLiteral };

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
  std::size_t i = 0;
  while (i < text.size()) {
    const auto c = static_cast<unsigned char>(text[i]);
    if (c == 0) fail("a NUL byte: this is not a text file");
    if (c == '\n') {
      if (state == State::Comment) state = State::Normal;
      if (state == State::Basic || state == State::Literal) state = State::Normal;  // the parser
      ++line;                                                                       // reports it
      column = 1;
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
      case State::Normal:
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
      case State::Comment:
        break;
      case State::Basic:
        if (c == '\\' && i + 1 < text.size() && text[i + 1] != '\n') advance = 2;
        if (c == '"') state = State::Normal;
        break;
      case State::Literal:
        if (c == '\'') state = State::Normal;
        break;
      case State::MultiBasic:
        if (c == '\\' && i + 1 < text.size() && text[i + 1] != '\n' && text[i + 1] != '\r')
          advance = 2;
        if (starts(i, "\"\"\"")) {
          state = State::Normal;
          advance = 3;
          while (advance < 5 && starts(i + advance, "\"")) ++advance;  // quotes ending the text
        }
        break;
      case State::MultiLiteral:
        if (starts(i, "'''")) {
          state = State::Normal;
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
