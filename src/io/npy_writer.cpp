#include "io/detail/npy_writer.hpp"

#include <fmt/format.h>
#include <bit>
#include <cstring>
#include <stdexcept>

namespace rubdyn {
namespace {

// Big enough for any shape's text, a multiple of 64 so that the data are aligned (as NumPy
// writes them); the row count is known only at the end, so the header's size must not depend
// on it.
constexpr std::size_t kHeaderSize = 128;
constexpr std::size_t kBufferSize = 1 << 20;

static_assert(std::endian::native == std::endian::little,
              "the .npy rows are written as the machine stores doubles: '<f8'");

}  // namespace

std::string npy_header(Index rows, Index columns) {
  std::string dict =
      fmt::format("{{'descr': '<f8', 'fortran_order': False, 'shape': ({}, {}), }}", rows, columns);
  const std::size_t preamble = 10;  // magic (6), version (2), header length (2)
  dict.resize(kHeaderSize - preamble - 1, ' ');
  dict += '\n';
  std::string header = "\x93NUMPY";
  header += '\x01';
  header += '\x00';
  const auto length = static_cast<std::uint16_t>(dict.size());
  header += static_cast<char>(length & 0xff);
  header += static_cast<char>(length >> 8);
  return header + dict;
}

NpyRowWriter::NpyRowWriter(const std::filesystem::path& path, Index columns)
    : file_(path), columns_(columns) {
  buffer_.reserve(kBufferSize);
  buffer_.assign(kHeaderSize, ' ');  // replaced by the real header at commit()
}

void NpyRowWriter::append(const Vector& row) {
  if (row.size() != columns_)
    throw std::invalid_argument(fmt::format("{}: a row of {} values where the file has {} columns",
                                            file_.target().string(), row.size(), columns_));
  const std::size_t bytes = static_cast<std::size_t>(columns_) * sizeof(double);
  if (buffer_.size() + bytes > kBufferSize) flush();
  const std::size_t at = buffer_.size();
  buffer_.resize(at + bytes);
  std::memcpy(buffer_.data() + at, row.data(), bytes);
  ++rows_;
}

void NpyRowWriter::flush() {
  file_.write(buffer_);
  buffer_.clear();
}

void NpyRowWriter::commit() {
  flush();
  file_.write_at(0, npy_header(rows_, columns_));
  file_.commit();
}

}  // namespace rubdyn
