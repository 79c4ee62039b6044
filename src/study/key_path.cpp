#include "rubdyn/study/key_path.hpp"

#include <fmt/format.h>

#include "rubdyn/core/error.hpp"

namespace rubdyn {
namespace {

bool bare_key_char(char c) {
  return (c >= 'a' && c <= 'z') || (c >= 'A' && c <= 'Z') || (c >= '0' && c <= '9') || c == '_' ||
         c == '-';
}

[[noreturn]] void bad_syntax(std::string_view path, const std::string& why) {
  throw InputError({}, std::string(path),
                   fmt::format("\"{}\" is not a key path ({}); write keys joined by dots and array "
                               "entries by their index from 1, e.g. \"interaction[1].stiffness\"",
                               path, why));
}

}  // namespace

std::vector<KeyPathStep> parse_key_path(std::string_view path) {
  std::vector<KeyPathStep> steps;
  std::size_t i = 0;
  if (path.empty()) bad_syntax(path, "it is empty");
  while (i < path.size()) {
    KeyPathStep step;
    while (i < path.size() && bare_key_char(path[i])) step.key += path[i++];
    if (step.key.empty()) bad_syntax(path, fmt::format("a key is missing at character {}", i + 1));
    if (i < path.size() && path[i] == '[') {
      const std::size_t close = path.find(']', i);
      if (close == std::string_view::npos) bad_syntax(path, "a '[' is not closed");
      const std::string_view digits = path.substr(i + 1, close - i - 1);
      if (digits.empty() || digits.size() > 9 ||
          digits.find_first_not_of("0123456789") != std::string_view::npos)
        bad_syntax(path, fmt::format("\"[{}]\" is not an index", digits));
      step.index = std::stoi(std::string(digits));
      if (*step.index < 1) bad_syntax(path, "indices count from 1");
      i = close + 1;
    }
    steps.push_back(std::move(step));
    if (i == path.size()) break;
    if (path[i] != '.')
      bad_syntax(path, fmt::format("unexpected '{}' at character {}", path[i], i + 1));
    if (++i == path.size()) bad_syntax(path, "it ends with '.'");
  }
  return steps;
}

}  // namespace rubdyn
