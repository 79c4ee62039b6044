// What this machine can hold, for the size checks made before a run or a sweep starts.
#pragma once

#include <filesystem>
#include <string>

namespace rubdyn::cli {

/// This machine's physical memory in bytes (0 if unknown).
double physical_memory();

/// Bytes free for an unprivileged user on the filesystem that will hold `dir` (its nearest
/// existing folder); 0 if unknown.
double free_disk(const std::filesystem::path& dir);

/// "589 GB", "3.2 MB": three significant digits, decimal units.
std::string bytes_text(double bytes);

}  // namespace rubdyn::cli
