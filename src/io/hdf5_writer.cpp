#include "io/detail/hdf5_writer.hpp"

#include <hdf5.h>

#include <fmt/format.h>
#include <algorithm>
#include <stdexcept>

namespace rubdyn {
namespace {

void check(herr_t status, const std::string& what) {
  if (status < 0) throw std::runtime_error(fmt::format("HDF5: {} failed", what));
}

hid_t check_id(hid_t id, const std::string& what) {
  if (id < 0) throw std::runtime_error(fmt::format("HDF5: {} failed", what));
  return id;
}

}  // namespace

bool hdf5_writer_available() { return true; }

Hdf5Writer::Hdf5Writer(const std::filesystem::path& path) {
  H5Eset_auto2(H5E_DEFAULT, nullptr, nullptr);  // errors are reported by exceptions instead
  file_ = check_id(H5Fcreate(path.c_str(), H5F_ACC_TRUNC, H5P_DEFAULT, H5P_DEFAULT),
                   "creating " + path.string());
}

Hdf5Writer::~Hdf5Writer() {
  if (file_ >= 0) H5Fclose(static_cast<hid_t>(file_));
}

void Hdf5Writer::close() {
  if (file_ >= 0) check(H5Fclose(static_cast<hid_t>(file_)), "closing the file");
  file_ = -1;
}

void Hdf5Writer::matrix(const std::string& path, const Matrix& data, const std::string& units,
                        const std::string& columns) {
  const hsize_t dims[2] = {static_cast<hsize_t>(data.rows()), static_cast<hsize_t>(data.cols())};
  const hid_t space = check_id(H5Screate_simple(2, dims, nullptr), "dataspace " + path);
  const hid_t dcpl = H5Pcreate(H5P_DATASET_CREATE);
  if (data.rows() > 0 && data.cols() > 0) {
    // Chunks under HDF5's default 1 MiB chunk cache: ≤ 2048 rows.
    const hsize_t chunk[2] = {std::min<hsize_t>(dims[0], 2048), dims[1]};
    H5Pset_chunk(dcpl, 2, chunk);
    H5Pset_shuffle(dcpl);
    H5Pset_deflate(dcpl, 4);
  }
  const hid_t lcpl = H5Pcreate(H5P_LINK_CREATE);
  H5Pset_create_intermediate_group(lcpl, 1);
  const hid_t set = check_id(H5Dcreate2(static_cast<hid_t>(file_), path.c_str(), H5T_IEEE_F64LE,
                                        space, lcpl, dcpl, H5P_DEFAULT),
                             "dataset " + path);
  // Eigen stores column-major; HDF5 expects row-major.
  const Eigen::Matrix<double, Eigen::Dynamic, Eigen::Dynamic, Eigen::RowMajor> rows = data;
  if (data.size() > 0)
    check(H5Dwrite(set, H5T_NATIVE_DOUBLE, H5S_ALL, H5S_ALL, H5P_DEFAULT, rows.data()),
          "writing " + path);
  H5Dclose(set);
  H5Pclose(lcpl);
  H5Pclose(dcpl);
  H5Sclose(space);
  attribute(path, "units", units);
  if (!columns.empty()) attribute(path, "columns", columns);
}

void Hdf5Writer::vector(const std::string& path, const std::vector<double>& data,
                        const std::string& units) {
  matrix(path, Eigen::Map<const Matrix>(data.data(), static_cast<Index>(data.size()), 1), units);
}

void Hdf5Writer::strings(const std::string& path, const std::vector<std::string>& data) {
  const hsize_t dims[1] = {static_cast<hsize_t>(data.size())};
  const hid_t space = check_id(H5Screate_simple(1, dims, nullptr), "dataspace " + path);
  const hid_t type = H5Tcopy(H5T_C_S1);
  H5Tset_size(type, H5T_VARIABLE);
  H5Tset_cset(type, H5T_CSET_UTF8);
  const hid_t lcpl = H5Pcreate(H5P_LINK_CREATE);
  H5Pset_create_intermediate_group(lcpl, 1);
  const hid_t set = H5Dcreate2(static_cast<hid_t>(file_), path.c_str(), type, space, lcpl,
                               H5P_DEFAULT, H5P_DEFAULT);
  if (set < 0) {  // release what was made before reporting
    H5Pclose(lcpl);
    H5Tclose(type);
    H5Sclose(space);
    check_id(set, "dataset " + path);
  }
  std::vector<const char*> pointers;
  for (const std::string& text : data) pointers.push_back(text.c_str());
  const herr_t status =
      data.empty() ? 0 : H5Dwrite(set, type, H5S_ALL, H5S_ALL, H5P_DEFAULT, pointers.data());
  H5Dclose(set);
  H5Pclose(lcpl);
  H5Tclose(type);
  H5Sclose(space);
  check(status, "writing " + path);
}

void Hdf5Writer::attribute(const std::string& path, const std::string& name,
                           const std::string& value) {
  const hid_t type = H5Tcopy(H5T_C_S1);
  H5Tset_size(type, value.size() + 1);  // room for the terminator of a NULLTERM string
  H5Tset_strpad(type, H5T_STR_NULLTERM);
  const hid_t space = H5Screate(H5S_SCALAR);
  const hid_t attr =
      check_id(H5Acreate_by_name(static_cast<hid_t>(file_), path.c_str(), name.c_str(), type, space,
                                 H5P_DEFAULT, H5P_DEFAULT, H5P_DEFAULT),
               "attribute " + name + " on " + path);
  check(H5Awrite(attr, type, value.c_str()), "writing attribute " + name);
  H5Aclose(attr);
  H5Sclose(space);
  H5Tclose(type);
}

}  // namespace rubdyn
