// A NumPy .npy file (format 1.0: little-endian float64, C order, shape rows × columns) written
// row by row as a run records them: a history too large for memory goes to the disk instead.
// The rows go to a TemporaryFile; commit() writes the header with the final row count and
// renames the file into place, so a run that stops early never leaves a file that looks whole.
#pragma once

#include <filesystem>
#include <string>

#include "io/detail/atomic_file.hpp"
#include "rubdyn/analysis/transient_analysis.hpp"

namespace rubdyn {

class NpyRowWriter final : public HistorySink {
 public:
  /// Throws std::runtime_error naming `path` if its temporary cannot be created.
  NpyRowWriter(const std::filesystem::path& path, Index columns);

  /// Appends one row of `columns` values; throws std::runtime_error naming the file (a full
  /// disk) or std::invalid_argument for a row of another size.
  void append(const Vector& row) override;
  Index rows() const { return rows_; }
  Index columns() const { return columns_; }
  /// Writes what is buffered and the header, flushes and renames onto the path.
  void commit();

 private:
  void flush();
  TemporaryFile file_;
  Index columns_;
  Index rows_ = 0;
  std::string buffer_;
};

/// The 128-byte header of a format 1.0 .npy file of rows × columns float64 values in C order.
std::string npy_header(Index rows, Index columns);

}  // namespace rubdyn
