// The model a command reads: a TOML model or a NASTRAN deck with the --units it was given; the
// deck's import notes go to stderr.
#pragma once

#include <optional>
#include <string>

#include "rubdyn/io/model_file.hpp"

namespace rubdyn::cli {

/// `units`: --units ("SI" or "in-lbf-s"), for a deck only.
ModelFile read_command_model(const std::string& path, const std::optional<std::string>& units);

}  // namespace rubdyn::cli
