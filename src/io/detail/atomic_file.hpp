// Output files are written to a temporary name beside the target and renamed into place, so a
// crash never leaves a half-written file under the final name.
#pragma once

#include <filesystem>
#include <string_view>

namespace rubdyn {

void write_file_atomically(const std::filesystem::path& path, std::string_view content);

/// The temporary name used for `path` while it is being written (same folder, same filesystem).
std::filesystem::path temporary_path_for(const std::filesystem::path& path);

/// Moves a finished temporary file onto its final name.
void commit_temporary(const std::filesystem::path& temporary, const std::filesystem::path& path);

}  // namespace rubdyn
