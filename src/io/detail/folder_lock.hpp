// An advisory lock on an output folder, held for a whole command, so that two rubdyn commands
// writing into one folder cannot mix their files: the second is refused at once.
#pragma once

#include <filesystem>

namespace rubdyn {

/// The lock file's name inside a locked folder.
inline constexpr const char* kLockFileName = ".rubdyn.lock";

class FolderLock {
 public:
  /// Locks `dir` (which must exist) with flock on `dir`/.rubdyn.lock, holding this process's id.
  /// Throws std::runtime_error naming the folder (and the holder's process id) if another
  /// command holds it.
  explicit FolderLock(const std::filesystem::path& dir);
  /// Removes the lock file, then releases the lock.
  ~FolderLock();
  FolderLock(const FolderLock&) = delete;
  FolderLock& operator=(const FolderLock&) = delete;

 private:
  std::filesystem::path file_;
  int fd_ = -1;
};

}  // namespace rubdyn
