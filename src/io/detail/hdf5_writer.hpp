// A small writer for HDF5 files of results: groups, chunked and compressed 2-D datasets of
// doubles, and string attributes for units. Wraps the HDF5 C library (Debian libhdf5-dev).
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
  /// Creates (truncates) the file; throws std::runtime_error on failure.
  explicit Hdf5Writer(const std::filesystem::path& path);
  ~Hdf5Writer();
  Hdf5Writer(const Hdf5Writer&) = delete;
  Hdf5Writer& operator=(const Hdf5Writer&) = delete;

  /// A rows × cols dataset of doubles, chunked (≤ 2048 rows) with shuffle + deflate, and a
  /// "units" attribute (and "columns" naming them, comma-separated, if given).
  void matrix(const std::string& path, const Matrix& data, const std::string& units,
              const std::string& columns = "");
  void vector(const std::string& path, const std::vector<double>& data, const std::string& units);
  /// A 1-D dataset of variable-length UTF-8 strings (e.g. a status or message per row).
  void strings(const std::string& path, const std::vector<std::string>& data);
  /// A string attribute on the object at `path` ("/" for the file).
  void attribute(const std::string& path, const std::string& name, const std::string& value);
  void close();

 private:
  long long file_ = -1;
};

}  // namespace rubdyn
