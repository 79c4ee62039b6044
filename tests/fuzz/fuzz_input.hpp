// What every harness does with an input: read it as a file's text and accept only the errors a
// reader may throw for bad input. Anything else escaping (another exception, a crash, a
// sanitizer report, a hang) is a finding.
#pragma once

#include <cstddef>
#include <cstdint>
#include <string_view>

#include "rubdyn/core/error.hpp"

namespace rubdyn::fuzz {

template <class Read>
int read_input(const std::uint8_t* data, std::size_t size, Read read) {
  const std::string_view text(reinterpret_cast<const char*>(data), size);
  try {
    read(text);
  } catch (const InputError&) {
  } catch (const ModelError&) {  // well-formed but physically unusable
  }
  return 0;
}

}  // namespace rubdyn::fuzz
