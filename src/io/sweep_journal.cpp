#include "io/detail/sweep_journal.hpp"

#include <fcntl.h>
#include <fmt/format.h>
#include <sys/stat.h>
#include <unistd.h>
#include <algorithm>
#include <cerrno>
#include <cstring>
#include <fstream>
#include <sstream>

#include "rubdyn/core/error.hpp"

namespace rubdyn {
namespace fs = std::filesystem;
namespace {

const char* kFingerprintLine = "# rubdyn sweep results; fingerprint ";

void write_all(int fd, const std::string& text, const fs::path& path) {
  std::size_t done = 0;
  while (done < text.size()) {
    const ssize_t n = ::write(fd, text.data() + done, text.size() - done);
    if (n < 0 && errno == EINTR) continue;
    if (n < 0)
      throw std::runtime_error(
          fmt::format("cannot write {}: {}", path.string(), std::strerror(errno)));
    done += static_cast<std::size_t>(n);
  }
  if (::fsync(fd) != 0)
    throw std::runtime_error(
        fmt::format("cannot flush {} to the disk: {}", path.string(), std::strerror(errno)));
}

}  // namespace

std::string sweep_fingerprint(const SweepDefinition& sweep, const SweepInputs& inputs) {
  std::uint64_t h = 14695981039346656037ull;
  auto add = [&h](std::string_view text) {
    for (unsigned char c : text) {
      h ^= c;
      h *= 1099511628211ull;
    }
    h ^= 0xff;  // a separator, so that moving text between parts changes the hash
    h *= 1099511628211ull;
  };
  add("rubdyn sweep 1");
  add(sweep_column_names(parameter_paths(sweep)));
  for (const auto& row : sweep.cases) {
    std::string line;
    for (double v : row) line += table_number(v) + ",";
    add(line);
  }
  add(inputs.study_text);
  add(inputs.model_text);
  return fmt::format("{:016x}", h);
}

std::string table_preamble(const std::string& fingerprint, UnitSystem units) {
  std::string u;
  for (const auto& c : kMetricColumns) {
    const std::string unit = metric_unit(c, units);
    if (!unit.empty()) u += fmt::format("{}{} {}", u.empty() ? "" : ", ", c.name, unit);
  }
  return fmt::format("{}{}\n# units: {}; parameters in the study's units\n", kFingerprintLine,
                     fingerprint, u);
}

fs::path journal_path(const fs::path& dir, int rank, int size) {
  return size > 1 ? dir / fmt::format("results.rank-{}.csv", rank) : dir / "results.csv";
}

std::vector<fs::path> journal_files(const fs::path& dir) {
  std::vector<fs::path> out;
  std::error_code ec;
  for (const auto& entry : fs::directory_iterator(dir, ec)) {
    const std::string name = entry.path().filename().string();
    if (name == "results.csv" ||
        (name.starts_with("results.rank-") && name.ends_with(".csv") && name.size() > 17))
      out.push_back(entry.path());
  }
  std::sort(out.begin(), out.end());
  return out;
}

SweepJournal::SweepJournal(const fs::path& path, const std::string& preamble,
                           const std::string& header)
    : path_(path) {
  fd_ = ::open(path.c_str(), O_WRONLY | O_CREAT | O_APPEND | O_NOFOLLOW | O_CLOEXEC, 0644);
  if (fd_ < 0)
    throw std::runtime_error(
        fmt::format("cannot open {}: {}", path.string(), std::strerror(errno)));
  struct stat st {};
  if (::fstat(fd_, &st) == 0 && st.st_size == 0) write_all(fd_, preamble + header + "\n", path_);
}

SweepJournal::~SweepJournal() {
  if (fd_ >= 0) ::close(fd_);
}

void SweepJournal::append(const std::string& line) {
  const std::lock_guard<std::mutex> lock(mutex_);
  write_all(fd_, line + "\n", path_);
}

JournalContents read_journals(const fs::path& dir, const std::string& fingerprint,
                              const SweepDefinition& sweep, UnitSystem units) {
  JournalContents out;
  const std::string header = sweep_csv_header(parameter_paths(sweep), units);
  for (const fs::path& file : journal_files(dir)) {
    std::string text;
    {
      std::ifstream in(file, std::ios::binary);
      std::ostringstream s;
      s << in.rdbuf();
      text = s.str();
    }
    if (text.empty()) continue;
    if (text.back() != '\n') {
      // A crash during a write: the last line is unfinished. Cut it off, so that the next row
      // appended starts on a line of its own.
      const std::size_t keep = text.rfind('\n') == std::string::npos ? 0 : text.rfind('\n') + 1;
      out.notes.push_back(fmt::format("{}: dropped an unfinished last line (\"{}\")", file.string(),
                                      text.substr(keep)));
      text.resize(keep);
      fs::resize_file(file, keep);
    }
    std::istringstream lines(text);
    std::string line;
    int number = 0;
    bool seen_header = false;
    while (std::getline(lines, line)) {
      ++number;
      if (number == 1) {
        if (!line.starts_with(kFingerprintLine))
          throw InputError({file.string(), 1, 1}, "",
                           "not a rubdyn sweep journal (no fingerprint line): remove it, or rerun "
                           "with --restart to start the sweep over");
        if (line.substr(std::strlen(kFingerprintLine)) != fingerprint)
          throw InputError(
              {file.string(), 1, 1}, "",
              fmt::format("these results belong to another sweep definition (fingerprint {}, "
                          "now {}): the cases, the study or its model changed since. Rerun with "
                          "--restart to discard them, or write to another folder with -o",
                          line.substr(std::strlen(kFingerprintLine)), fingerprint));
        continue;
      }
      if (line.starts_with("#")) continue;
      if (!seen_header) {
        if (line != header)
          throw InputError({file.string(), number, 1}, "",
                           fmt::format("unexpected column header (expected \"{}\"): rerun with "
                                       "--restart to start the sweep over",
                                       header));
        seen_header = true;
        continue;
      }
      SweepRecord r;
      try {
        r = parse_sweep_csv_line(line, sweep.parameters.size());
      } catch (const InputError& e) {
        throw InputError({file.string(), number, 1}, "",
                         fmt::format("malformed row ({}): remove the line, or rerun with "
                                     "--restart to start the sweep over",
                                     e.detail()));
      }
      if (r.id >= sweep.cases.size())
        throw InputError({file.string(), number, 1}, "",
                         fmt::format("case {} does not exist in this sweep", r.id));
      for (std::size_t k = 0; k < r.values.size(); ++k)
        if (table_number(r.values[k]) != table_number(sweep.cases[r.id][k]))
          throw InputError(
              {file.string(), number, 1}, "",
              fmt::format("case {} has {} = {} here, {} in the sweep", r.id,
                          sweep.parameters[k].path, r.values[k], sweep.cases[r.id][k]));
      if (r.status == "interrupted") continue;  // never written, but harmless: it reruns
      out.records.emplace(r.id, std::move(r));  // the first row of a case wins
    }
    if (!seen_header) fs::resize_file(file, 0);  // an unfinished header: nothing was recorded
  }
  return out;
}

}  // namespace rubdyn
