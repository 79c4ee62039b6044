#include "io/detail/hdf5_writer.hpp"

#include <hdf5.h>

#include <fmt/format.h>
#include <algorithm>
#include <stdexcept>
#include <string>

#include "io/detail/atomic_file.hpp"

namespace rubdyn {
namespace {

// An HDF5 id released at the end of its scope, also when a write throws (a sweep that goes on
// after a full disk must not keep files and memory of the failed one).
class Owned {
 public:
  Owned(hid_t id, herr_t (*release)(hid_t)) : id_(id), release_(release) {}
  ~Owned() {
    if (id_ >= 0) release_(id_);
  }
  Owned(const Owned&) = delete;
  Owned& operator=(const Owned&) = delete;
  hid_t get() const { return id_; }

 private:
  hid_t id_;
  herr_t (*release_)(hid_t);
};

}  // namespace

void Hdf5Writer::check(int status, const std::string& what) const {
  if (status < 0)
    throw std::runtime_error(fmt::format("cannot write {}: HDF5: {} failed", path_.string(), what));
}

long long Hdf5Writer::check_id(long long id, const std::string& what) const {
  check(id < 0 ? -1 : 0, what);
  return id;
}

bool hdf5_writer_available() { return true; }

Hdf5Writer::Hdf5Writer(const std::filesystem::path& path, int deflate_level)
    : path_(path), deflate_level_(deflate_level) {
  if (deflate_level < 0 || deflate_level > 9)
    throw std::invalid_argument(
        fmt::format("HDF5 deflate level {}: expected 0 (none) to 9", deflate_level));
  H5Eset_auto2(H5E_DEFAULT, nullptr, nullptr);  // errors are reported by exceptions instead
  // In memory, grown 1 MiB at a time, never backed by a file of HDF5's own; a strong close
  // closes whatever a failed call left open in it.
  const Owned access(H5Pcreate(H5P_FILE_ACCESS), H5Pclose);
  check(H5Pset_fapl_core(access.get(), 1 << 20, 0), "setting up the file in memory");
  H5Pset_fclose_degree(access.get(), H5F_CLOSE_STRONG);
  // The name only identifies the file within HDF5 (no file is opened by it).
  file_ = check_id(H5Fcreate(path.c_str(), H5F_ACC_TRUNC, H5P_DEFAULT, access.get()),
                   "creating the file");
}

Hdf5Writer::~Hdf5Writer() {
  if (file_ >= 0) H5Fclose(static_cast<hid_t>(file_));  // in memory: nothing is written
}

void Hdf5Writer::commit() {
  check(H5Fflush(static_cast<hid_t>(file_), H5F_SCOPE_GLOBAL), "flushing the file");
  const ssize_t size = H5Fget_file_image(static_cast<hid_t>(file_), nullptr, 0);
  check(size < 0 ? -1 : 0, "measuring the file");
  std::string image(static_cast<std::size_t>(size), '\0');
  check(H5Fget_file_image(static_cast<hid_t>(file_), image.data(), image.size()) == size ? 0 : -1,
        "copying the file");
  const long long file = file_;
  file_ = -1;
  check(H5Fclose(static_cast<hid_t>(file)), "closing the file");
  write_file_atomically(path_, image);  // its errors name the file as well
}

void Hdf5Writer::matrix(const std::string& path, const Matrix& data, const std::string& units,
                        const std::string& columns) {
  const hsize_t dims[2] = {static_cast<hsize_t>(data.rows()), static_cast<hsize_t>(data.cols())};
  const Owned space(check_id(H5Screate_simple(2, dims, nullptr), "dataspace " + path), H5Sclose);
  const Owned dcpl(H5Pcreate(H5P_DATASET_CREATE), H5Pclose);
  // Compressed data is chunked, under HDF5's default 1 MiB chunk cache (≤ 2048 rows); data
  // as it is stays contiguous, one copy into the file.
  if (deflate_level_ > 0 && data.rows() > 0 && data.cols() > 0) {
    const hsize_t chunk[2] = {std::min<hsize_t>(dims[0], 2048), dims[1]};
    H5Pset_chunk(dcpl.get(), 2, chunk);
    H5Pset_shuffle(dcpl.get());
    H5Pset_deflate(dcpl.get(), static_cast<unsigned>(deflate_level_));
  }
  const Owned lcpl(H5Pcreate(H5P_LINK_CREATE), H5Pclose);
  H5Pset_create_intermediate_group(lcpl.get(), 1);
  {
    const Owned set(check_id(H5Dcreate2(static_cast<hid_t>(file_), path.c_str(), H5T_IEEE_F64LE,
                                        space.get(), lcpl.get(), dcpl.get(), H5P_DEFAULT),
                             "dataset " + path),
                    H5Dclose);
    // Eigen stores column-major; HDF5 expects row-major.
    const Eigen::Matrix<double, Eigen::Dynamic, Eigen::Dynamic, Eigen::RowMajor> rows = data;
    if (data.size() > 0)
      check(H5Dwrite(set.get(), H5T_NATIVE_DOUBLE, H5S_ALL, H5S_ALL, H5P_DEFAULT, rows.data()),
            "writing " + path);
  }
  attribute(path, "units", units);
  if (!columns.empty()) attribute(path, "columns", columns);
}

void Hdf5Writer::vector(const std::string& path, const std::vector<double>& data,
                        const std::string& units) {
  matrix(path, Eigen::Map<const Matrix>(data.data(), static_cast<Index>(data.size()), 1), units);
}

void Hdf5Writer::strings(const std::string& path, const std::vector<std::string>& data) {
  const hsize_t dims[1] = {static_cast<hsize_t>(data.size())};
  const Owned space(check_id(H5Screate_simple(1, dims, nullptr), "dataspace " + path), H5Sclose);
  const Owned type(H5Tcopy(H5T_C_S1), H5Tclose);
  H5Tset_size(type.get(), H5T_VARIABLE);
  H5Tset_cset(type.get(), H5T_CSET_UTF8);
  const Owned lcpl(H5Pcreate(H5P_LINK_CREATE), H5Pclose);
  H5Pset_create_intermediate_group(lcpl.get(), 1);
  const Owned set(check_id(H5Dcreate2(static_cast<hid_t>(file_), path.c_str(), type.get(),
                                      space.get(), lcpl.get(), H5P_DEFAULT, H5P_DEFAULT),
                           "dataset " + path),
                  H5Dclose);
  std::vector<const char*> pointers;
  for (const std::string& text : data) pointers.push_back(text.c_str());
  if (!data.empty())
    check(H5Dwrite(set.get(), type.get(), H5S_ALL, H5S_ALL, H5P_DEFAULT, pointers.data()),
          "writing " + path);
}

void Hdf5Writer::attribute(const std::string& path, const std::string& name,
                           const std::string& value) {
  const Owned type(H5Tcopy(H5T_C_S1), H5Tclose);
  H5Tset_size(type.get(), value.size() + 1);  // room for the terminator of a NULLTERM string
  H5Tset_strpad(type.get(), H5T_STR_NULLTERM);
  const Owned space(H5Screate(H5S_SCALAR), H5Sclose);
  const Owned attr(
      check_id(H5Acreate_by_name(static_cast<hid_t>(file_), path.c_str(), name.c_str(), type.get(),
                                 space.get(), H5P_DEFAULT, H5P_DEFAULT, H5P_DEFAULT),
               "attribute " + name + " on " + path),
      H5Aclose);
  check(H5Awrite(attr.get(), type.get(), value.c_str()), "writing attribute " + name);
}

}  // namespace rubdyn
