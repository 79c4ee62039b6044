// The bytes of a TOML text are checked before toml++ sees them: toml++ 3.3 (Debian) reaches its
// own assertions or __builtin_unreachable on some malformed bytes (a NUL after '[', a bare key
// followed by a non-ASCII letter), so those never reach it.
#pragma once

#include <string>
#include <string_view>

namespace rubdyn {

/// Throws InputError at the line and column (in characters) of the first NUL or other control
/// character (tab, line feed and CR LF are allowed), invalid UTF-8, or non-ASCII character
/// outside a string or comment (TOML 1.0 keys and values are ASCII).
void check_toml_bytes(std::string_view text, const std::string& source_name);

}  // namespace rubdyn
