#include "rubdyn/core/error.hpp"

#include <fmt/format.h>

namespace rubdyn {
namespace {

std::string format_input_error(const SourceLocation& where, const std::string& key,
                               const std::string& message) {
  std::string prefix = where.file.empty() ? std::string("<input>") : where.file;
  if (where.line > 0) prefix += fmt::format(":{}:{}", where.line, where.column);
  if (key.empty()) return fmt::format("{}: {}", prefix, message);
  return fmt::format("{}: '{}': {}", prefix, key, message);
}

}  // namespace

InputError::InputError(SourceLocation where, std::string key, std::string message)
    : std::runtime_error(format_input_error(where, key, message)),
      where_(std::move(where)),
      key_(std::move(key)),
      detail_(std::move(message)) {}

}  // namespace rubdyn
