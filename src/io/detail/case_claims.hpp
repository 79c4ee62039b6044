// Cases of a sweep shared out among processes as they go: a process runs a case only after it
// has claimed it, by creating the case's file in a claims folder with O_CREAT | O_EXCL, which
// exactly one creator wins (also on NFS, which MPI ranks on several machines share). A rank that
// finishes early claims the next free case, so uneven cases (a diverging one stops early, a rub
// that lasts runs long) never leave a rank idle while cases remain.
#pragma once

#include <cstddef>
#include <filesystem>

namespace rubdyn {

/// The claims folder's name inside a sweep's output folder.
inline constexpr const char* kClaimsFolderName = ".claims";

class CaseClaims {
 public:
  /// Claims in `folder`, which must exist (made by start_claims).
  explicit CaseClaims(std::filesystem::path folder);
  /// True if this call claimed case `id`; false if some process had claimed it before. Throws
  /// std::runtime_error naming the file for any other failure (a full disk, no permission).
  bool claim(std::size_t id) const;

 private:
  std::filesystem::path folder_;
};

/// Empties (or makes) `dir`/.claims for a new sweep and returns its path. Call it only while
/// holding the output folder's lock: claims of an earlier, killed sweep are forgotten (its
/// unrecorded cases run again).
std::filesystem::path start_claims(const std::filesystem::path& dir);

/// Removes `dir`/.claims once every process is done with it.
void remove_claims(const std::filesystem::path& dir);

}  // namespace rubdyn
