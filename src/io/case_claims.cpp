#include "io/detail/case_claims.hpp"

#include <fcntl.h>
#include <fmt/format.h>
#include <unistd.h>

#include <cerrno>
#include <cstring>
#include <stdexcept>
#include <string>
#include <system_error>

namespace rubdyn {

namespace fs = std::filesystem;

CaseClaims::CaseClaims(fs::path folder) : folder_(std::move(folder)) {}

bool CaseClaims::claim(std::size_t id) const {
  const fs::path file = folder_ / fmt::format("case-{:06d}", id);
  const int fd = ::open(file.c_str(), O_WRONLY | O_CREAT | O_EXCL | O_CLOEXEC, 0644);
  if (fd >= 0) {
    ::close(fd);
    return true;
  }
  if (errno == EEXIST) return false;
  throw std::runtime_error(fmt::format("cannot claim the sweep's case {}: {}: {}", id,
                                       file.string(), std::strerror(errno)));
}

fs::path start_claims(const fs::path& dir) {
  const fs::path folder = dir / kClaimsFolderName;
  std::error_code ec;
  fs::remove_all(folder, ec);
  if (ec)
    throw std::runtime_error(
        fmt::format("cannot clear {} of an earlier sweep: {}", folder.string(), ec.message()));
  fs::create_directories(folder, ec);
  if (ec)
    throw std::runtime_error(fmt::format("cannot make {}: {}", folder.string(), ec.message()));
  return folder;
}

void remove_claims(const fs::path& dir) {
  std::error_code ec;
  fs::remove_all(dir / kClaimsFolderName, ec);  // left behind, it is cleared by the next sweep
}

}  // namespace rubdyn
