#include "output_folder.hpp"

#include <fmt/format.h>

#include "io/detail/atomic_file.hpp"

namespace rubdyn::cli {

OutputFolder claim_output_folder(const std::filesystem::path& dir) {
  std::filesystem::create_directories(dir);
  OutputFolder folder{dir, std::make_unique<FolderLock>(dir)};
  if (const std::size_t n = remove_stale_temporaries(dir); n > 0)
    fmt::print(stderr, "note: removed {} temporary file(s) an interrupted run left in {}\n", n,
               dir.string());
  return folder;
}

}  // namespace rubdyn::cli
