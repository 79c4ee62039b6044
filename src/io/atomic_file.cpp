#include "io/detail/atomic_file.hpp"

#include <fcntl.h>
#include <fmt/format.h>
#include <unistd.h>
#include <cerrno>
#include <cstring>
#include <random>
#include <stdexcept>

#include "io/detail/folder_lock.hpp"

namespace rubdyn {
namespace fs = std::filesystem;
namespace {

constexpr std::string_view kSuffix = ".rubdyn-tmp";
constexpr std::size_t kRandomLength = 8;
constexpr std::string_view kAlphabet =
    "abcdefghijklmnopqrstuvwxyzABCDEFGHIJKLMNOPQRSTUVWXYZ0123456789";

std::string random_tag() {
  thread_local std::mt19937_64 engine{std::random_device{}()};
  std::uniform_int_distribution<std::size_t> pick(0, kAlphabet.size() - 1);
  std::string tag(kRandomLength, ' ');
  for (char& c : tag) c = kAlphabet[pick(engine)];
  return tag;
}

std::runtime_error failure(const fs::path& target, const std::string& what) {
  return std::runtime_error(fmt::format("cannot write {}: {}", target.string(), what));
}

// Flushes a folder to the disk, so that a power loss cannot lose the rename.
void sync_folder(const fs::path& dir) {
  const int fd = ::open(dir.empty() ? "." : dir.c_str(), O_RDONLY | O_DIRECTORY | O_CLOEXEC);
  if (fd < 0) return;
  ::fsync(fd);
  ::close(fd);
}

}  // namespace

TemporaryFile::TemporaryFile(const fs::path& target) : target_(target) {
  // O_EXCL: never an existing file, and (with O_NOFOLLOW) never through a symbolic link; a
  // random name so that nobody can plant one in advance. 0666 less the umask, as for any file.
  for (int attempt = 0; attempt < 100; ++attempt) {
    path_ = target.parent_path() /
            fmt::format(".{}.{}{}", target.filename().string(), random_tag(), kSuffix);
    fd_ = ::open(path_.c_str(), O_WRONLY | O_CREAT | O_EXCL | O_NOFOLLOW | O_CLOEXEC, 0666);
    if (fd_ >= 0) return;
    if (errno != EEXIST) break;
  }
  throw failure(target, fmt::format("cannot create a temporary file: {}", std::strerror(errno)));
}

TemporaryFile::~TemporaryFile() {
  if (fd_ >= 0) ::close(fd_);
  if (!committed_) ::unlink(path_.c_str());
}

void TemporaryFile::write(std::string_view content) {
  while (!content.empty()) {
    const ssize_t n = ::write(fd_, content.data(), content.size());
    if (n < 0 && errno == EINTR) continue;
    if (n < 0) throw failure(target_, std::strerror(errno));
    content.remove_prefix(static_cast<std::size_t>(n));
  }
}

void TemporaryFile::write_at(std::size_t offset, std::string_view content) {
  while (!content.empty()) {
    const ssize_t n = ::pwrite(fd_, content.data(), content.size(), static_cast<off_t>(offset));
    if (n < 0 && errno == EINTR) continue;
    if (n < 0) throw failure(target_, std::strerror(errno));
    content.remove_prefix(static_cast<std::size_t>(n));
    offset += static_cast<std::size_t>(n);
  }
}

void TemporaryFile::commit() {
  // fsync and close report delayed write errors (a full disk on a network filesystem).
  if (::fsync(fd_) != 0) throw failure(target_, std::strerror(errno));
  const int fd = fd_;
  fd_ = -1;
  if (::close(fd) != 0) throw failure(target_, std::strerror(errno));
  if (::rename(path_.c_str(), target_.c_str()) != 0) throw failure(target_, std::strerror(errno));
  committed_ = true;
  sync_folder(target_.parent_path());
}

void write_file_atomically(const fs::path& path, std::string_view content) {
  TemporaryFile file(path);
  file.write(content);
  file.commit();
}

bool is_temporary_name(const std::string& name) {
  // ".NAME." + random tag + suffix, with a non-empty NAME.
  const std::size_t fixed = 2 + kRandomLength + kSuffix.size();
  if (name.size() <= fixed || name.front() != '.' || !name.ends_with(kSuffix)) return false;
  const std::size_t tag = name.size() - kSuffix.size() - kRandomLength;
  if (name[tag - 1] != '.') return false;
  for (std::size_t i = tag; i < tag + kRandomLength; ++i)
    if (kAlphabet.find(name[i]) == std::string_view::npos) return false;
  return true;
}

std::size_t remove_stale_temporaries(const fs::path& dir) {
  std::size_t removed = 0;
  std::error_code ec;
  auto it =
      fs::recursive_directory_iterator(dir, fs::directory_options::skip_permission_denied, ec);
  for (; !ec && it != fs::recursive_directory_iterator(); it.increment(ec)) {
    const fs::directory_entry& entry = *it;
    std::error_code type_ec;
    if (entry.is_directory(type_ec) && !entry.is_symlink(type_ec)) {
      // Another command's output folder inside this one has its own temporaries.
      if (fs::exists(entry.path() / kLockFileName, type_ec)) it.disable_recursion_pending();
      continue;
    }
    if (!entry.is_regular_file(type_ec) || entry.is_symlink(type_ec)) continue;
    if (!is_temporary_name(entry.path().filename().string())) continue;
    if (fs::remove(entry.path(), type_ec)) ++removed;
  }
  return removed;
}

}  // namespace rubdyn
