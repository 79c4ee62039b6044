// The journal of a sweep: every finished case is appended to a CSV file as one row of the results
// table (sweep_table.hpp) and flushed to the disk (fsync) at once, so a killed sweep loses no
// finished case. Each file starts with the sweep's fingerprint, so results of another definition
// are never mixed in. A process writes only its own journal: `results.csv`, or
// `results.rank-<r>.csv` for MPI rank r; on restart every journal in the folder is read.
#pragma once

#include <filesystem>
#include <map>
#include <mutex>
#include <string>
#include <vector>

#include "rubdyn/core/units.hpp"
#include "rubdyn/io/sweep_reader.hpp"
#include "rubdyn/io/sweep_studies.hpp"
#include "rubdyn/io/sweep_table.hpp"

namespace rubdyn {

/// 16 hex digits (FNV-1a, 64 bits) of the case table (paths and values), the base study's text
/// and its model file's text: what the results depend on.
std::string sweep_fingerprint(const SweepDefinition& sweep, const SweepInputs& inputs);

/// The lines before the column header of every journal and results table:
/// "# rubdyn sweep results; fingerprint <hex>" and "# units: <metric> <unit>, …".
std::string table_preamble(const std::string& fingerprint, UnitSystem units);

/// The journal file of MPI rank `rank` of `size` processes (results.csv without MPI).
std::filesystem::path journal_path(const std::filesystem::path& dir, int rank, int size);
/// Every journal in `dir`: results.csv and results.rank-*.csv, sorted by name.
std::vector<std::filesystem::path> journal_files(const std::filesystem::path& dir);

/// Appends rows to one journal; safe to call from several threads.
class SweepJournal {
 public:
  /// Opens `path` for appending (creating it); an empty file gets `preamble` and `header` first.
  SweepJournal(const std::filesystem::path& path, const std::string& preamble,
               const std::string& header);
  ~SweepJournal();
  SweepJournal(const SweepJournal&) = delete;
  SweepJournal& operator=(const SweepJournal&) = delete;
  /// Writes `line` and a newline in one write and waits until it is on the disk.
  void append(const std::string& line);

 private:
  std::filesystem::path path_;
  int fd_ = -1;
  std::mutex mutex_;
};

struct JournalContents {
  std::map<std::size_t, SweepRecord> records;  ///< finished cases by id
  std::vector<std::string> notes;              ///< e.g. an unfinished last line that was dropped
};

/// Reads every journal in `dir`. An unfinished last line (a crash during the write) is cut off
/// the file and noted. Throws InputError if a journal belongs to another sweep definition (its
/// fingerprint differs: rerun with --restart), has another column header (`units`: the cases'
/// unit system, in the metric columns' names) or a malformed row before its last line.
JournalContents read_journals(const std::filesystem::path& dir, const std::string& fingerprint,
                              const SweepDefinition& sweep, UnitSystem units);

}  // namespace rubdyn
