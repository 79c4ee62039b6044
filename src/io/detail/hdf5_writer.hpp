// A small writer for HDF5 files of results: groups, chunked (optionally compressed) 2-D datasets
// of doubles, and string attributes for units. Wraps the HDF5 C library (Debian libhdf5-dev).
// The file is built in memory (HDF5's core driver) and written by rubdyn itself, through a
// temporary renamed into place: HDF5 never meets a disk error. (When its writes or its close
// fail on a full disk, HDF5 1.12 keeps the file in its tables and crashes at exit closing it.)
#pragma once

#include <filesystem>
#include <string>
#include <vector>

#include "rubdyn/core/types.hpp"

namespace rubdyn {

/// False if rubdyn was built without HDF5 (RUBDYN_WITH_HDF5=OFF): then every Hdf5Writer
/// constructor throws std::runtime_error and callers skip their .h5 files.
bool hdf5_writer_available();

class Hdf5Writer {
 public:
  /// Starts the file that commit() writes to `path`; errors are std::runtime_error naming it.
  /// `deflate_level` 1-9 compresses the matrices (shuffle + deflate); 0 stores them as they are.
  explicit Hdf5Writer(const std::filesystem::path& path, int deflate_level = 0);
  ~Hdf5Writer();
  Hdf5Writer(const Hdf5Writer&) = delete;
  Hdf5Writer& operator=(const Hdf5Writer&) = delete;

  /// A rows × cols dataset of doubles, chunked (≤ 2048 rows), compressed at the writer's level, and
  /// a "units" attribute (and "columns" naming them, comma-separated, if given).
  void matrix(const std::string& path, const Matrix& data, const std::string& units,
              const std::string& columns = "");
  void vector(const std::string& path, const std::vector<double>& data, const std::string& units);
  /// A 1-D dataset of variable-length UTF-8 strings (e.g. a status or message per row).
  void strings(const std::string& path, const std::vector<std::string>& data);
  /// A string attribute on the object at `path` ("/" for the file).
  void attribute(const std::string& path, const std::string& name, const std::string& value);
  /// Writes the file to its path (atomically: a temporary renamed into place, removed if the
  /// write fails) and closes it. Without commit() nothing is written.
  void commit();

 private:
  void check(int status, const std::string& what) const;
  long long check_id(long long id, const std::string& what) const;
  std::filesystem::path path_;
  int deflate_level_ = 0;
  long long file_ = -1;
};

}  // namespace rubdyn
