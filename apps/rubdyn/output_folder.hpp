// The output folder of a command: created, locked for the whole command (a second command on
// the same folder is refused instead of mixing its files in) and cleared of the temporaries a
// killed earlier run left.
#pragma once

#include <filesystem>
#include <memory>

#include "io/detail/folder_lock.hpp"

namespace rubdyn::cli {

struct OutputFolder {
  std::filesystem::path dir;
  std::unique_ptr<FolderLock> lock;  ///< held until the command ends
};

/// Throws std::runtime_error (exit code 3) if the folder cannot be made or another command
/// holds it.
OutputFolder claim_output_folder(const std::filesystem::path& dir);

}  // namespace rubdyn::cli
