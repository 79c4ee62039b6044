#include "model_input.hpp"

#include <fmt/format.h>
#include <stdexcept>

namespace rubdyn::cli {

ModelFile read_command_model(const std::string& path, const std::optional<std::string>& units) {
  std::optional<UnitSystem> system;
  if (units) {
    system = parse_unit_system(*units);
    if (!system)
      throw std::invalid_argument(fmt::format("--units '{}': expected SI or in-lbf-s", *units));
  }
  ModelFile file = read_model_or_deck(path, system);
  for (const std::string& note : file.notes) fmt::print(stderr, "note: {}: {}\n", path, note);
  return file;
}

}  // namespace rubdyn::cli
