#include "io/detail/folder_lock.hpp"

#include <fcntl.h>
#include <fmt/format.h>
#include <sys/file.h>
#include <sys/stat.h>
#include <unistd.h>
#include <cerrno>
#include <cstring>
#include <stdexcept>
#include <string>

namespace rubdyn {
namespace {

// The process id the holder wrote, or "" if it cannot be read.
std::string holder(int fd) {
  char buffer[32] = {};
  const ssize_t n = ::pread(fd, buffer, sizeof buffer - 1, 0);
  std::string text(buffer, n > 0 ? static_cast<std::size_t>(n) : 0);
  while (!text.empty() && (text.back() == '\n' || text.back() == ' ')) text.pop_back();
  return text;
}

}  // namespace

FolderLock::FolderLock(const std::filesystem::path& dir) : file_(dir / kLockFileName) {
  // The holder removes the file when it is done. A process that opened the file just before
  // that would lock a removed file, so after locking, the file must still be the one at the
  // path; otherwise it tries again on the new one.
  for (int attempt = 0; attempt < 100; ++attempt) {
    fd_ = ::open(file_.c_str(), O_RDWR | O_CREAT | O_NOFOLLOW | O_CLOEXEC, 0644);
    if (fd_ < 0)
      throw std::runtime_error(
          fmt::format("cannot lock the output folder {}: {}", dir.string(), std::strerror(errno)));
    if (::flock(fd_, LOCK_EX | LOCK_NB) != 0) {
      const int error = errno;
      const std::string pid = holder(fd_);
      ::close(fd_);
      fd_ = -1;
      if (error == EWOULDBLOCK)
        throw std::runtime_error(fmt::format(
            "the output folder {} is in use by another rubdyn command{}; wait for it to end or "
            "choose another folder with -o",
            dir.string(), pid.empty() ? "" : fmt::format(" (process {})", pid)));
      throw std::runtime_error(
          fmt::format("cannot lock the output folder {}: {}", dir.string(), std::strerror(error)));
    }
    struct stat held {
    }, named{};
    if (::fstat(fd_, &held) == 0 && ::lstat(file_.c_str(), &named) == 0 &&
        held.st_dev == named.st_dev && held.st_ino == named.st_ino) {
      const std::string pid = std::to_string(static_cast<long>(::getpid())) + "\n";
      // The id only serves the message of a refused command: the lock holds without it.
      if (::ftruncate(fd_, 0) == 0) (void)!::pwrite(fd_, pid.data(), pid.size(), 0);
      return;
    }
    ::close(fd_);
    fd_ = -1;
  }
  throw std::runtime_error(fmt::format("cannot lock the output folder {}", dir.string()));
}

FolderLock::~FolderLock() {
  if (fd_ < 0) return;
  ::unlink(file_.c_str());
  ::close(fd_);
}

}  // namespace rubdyn
