// Formatted text appended to a string in place: a table of 10⁵ rows made with
// `out += fmt::format(…)` allocates a temporary string for every value.
#pragma once

#include <fmt/format.h>

#include <iterator>
#include <string>
#include <utility>

namespace rubdyn {

template <class... Args>
void append_format(std::string& out, fmt::format_string<Args...> format, Args&&... args) {
  fmt::format_to(std::back_inserter(out), format, std::forward<Args>(args)...);
}

}  // namespace rubdyn
