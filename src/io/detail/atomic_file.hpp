// Output files are written to a temporary file beside the target and renamed into place, so a
// crash never leaves a half-written file under the final name. Temporaries are created
// exclusively under an unpredictable name (O_CREAT|O_EXCL|O_NOFOLLOW), so a file or symbolic link
// planted under that name is never written through, and they are removed when a write fails.
#pragma once

#include <cstddef>
#include <filesystem>
#include <string>
#include <string_view>

namespace rubdyn {

/// Writes `content` to `path` through a TemporaryFile; throws std::runtime_error naming `path`.
void write_file_atomically(const std::filesystem::path& path, std::string_view content);

/// A new, empty file `.NAME.XXXXXXXX.rubdyn-tmp` beside `target`, open for writing. It is removed
/// when destroyed unless commit() renamed it onto `target`.
class TemporaryFile {
 public:
  explicit TemporaryFile(const std::filesystem::path& target);
  ~TemporaryFile();
  TemporaryFile(const TemporaryFile&) = delete;
  TemporaryFile& operator=(const TemporaryFile&) = delete;

  const std::filesystem::path& path() const { return path_; }
  const std::filesystem::path& target() const { return target_; }
  /// The open descriptor (for a child process's output); −1 after commit().
  int descriptor() const { return fd_; }
  /// Appends all of `content`; throws std::runtime_error naming the target (e.g. a full disk).
  void write(std::string_view content);
  /// Overwrites bytes from `offset` (a header whose content is known only at the end).
  void write_at(std::size_t offset, std::string_view content);
  /// Flushes the data to the disk, closes and renames onto the target; throws on failure (the
  /// temporary is then removed).
  void commit();

 private:
  std::filesystem::path target_, path_;
  int fd_ = -1;
  bool committed_ = false;
};

/// True for the names TemporaryFile makes (and only those).
bool is_temporary_name(const std::string& filename);

/// Removes the temporaries an earlier, killed run left in `dir` and its subfolders (only names
/// of TemporaryFile's pattern; folders that hold another output folder's lock file are left
/// alone). Call it only while holding the folder's lock. Returns how many were removed.
std::size_t remove_stale_temporaries(const std::filesystem::path& dir);

}  // namespace rubdyn
