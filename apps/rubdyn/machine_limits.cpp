#include "machine_limits.hpp"

#include <fmt/format.h>
#include <sys/statvfs.h>
#include <unistd.h>

namespace rubdyn::cli {

namespace fs = std::filesystem;

double physical_memory() {
  const long pages = ::sysconf(_SC_PHYS_PAGES), page = ::sysconf(_SC_PAGE_SIZE);
  return pages > 0 && page > 0 ? static_cast<double>(pages) * static_cast<double>(page) : 0.0;
}

double free_disk(const fs::path& dir) {
  std::error_code ec;
  fs::path existing = fs::absolute(dir, ec);
  if (ec) return 0.0;
  while (!fs::exists(existing, ec) && existing.has_parent_path() &&
         existing != existing.parent_path())
    existing = existing.parent_path();
  struct statvfs s {};
  if (::statvfs(existing.c_str(), &s) != 0) return 0.0;
  return static_cast<double>(s.f_bavail) * static_cast<double>(s.f_frsize);
}

std::string bytes_text(double bytes) {
  if (bytes >= 1e12) return fmt::format("{:.3g} TB", bytes / 1e12);
  if (bytes >= 1e9) return fmt::format("{:.3g} GB", bytes / 1e9);
  if (bytes >= 1e6) return fmt::format("{:.3g} MB", bytes / 1e6);
  return fmt::format("{:.3g} kB", bytes / 1e3);
}

}  // namespace rubdyn::cli
