// The HDF5 writer reads back what it wrote: the values exactly, their units, and the filters its
// level asks for (none at 0, shuffle + deflate at 1-9, which make the file smaller).
#include <gtest/gtest.h>
#include <hdf5.h>
#include <unistd.h>

#include <cmath>
#include <filesystem>
#include <stdexcept>
#include <string>

#include "io/detail/hdf5_writer.hpp"

namespace rubdyn {
namespace {

namespace fs = std::filesystem;

struct ReadBack {
  Matrix data;
  int filters = -1;
  std::string units;
};

ReadBack read_back(const fs::path& file, const std::string& name) {
  ReadBack r;
  const hid_t f = H5Fopen(file.c_str(), H5F_ACC_RDONLY, H5P_DEFAULT);
  EXPECT_GE(f, 0) << file;
  const hid_t set = H5Dopen2(f, name.c_str(), H5P_DEFAULT);
  const hid_t space = H5Dget_space(set);
  hsize_t dims[2] = {};
  H5Sget_simple_extent_dims(space, dims, nullptr);
  Eigen::Matrix<double, Eigen::Dynamic, Eigen::Dynamic, Eigen::RowMajor> rows(dims[0], dims[1]);
  H5Dread(set, H5T_NATIVE_DOUBLE, H5S_ALL, H5S_ALL, H5P_DEFAULT, rows.data());
  r.data = rows;
  const hid_t dcpl = H5Dget_create_plist(set);
  r.filters = H5Pget_nfilters(dcpl);
  const hid_t attr = H5Aopen(set, "units", H5P_DEFAULT);
  const hid_t type = H5Aget_type(attr);
  std::string text(H5Tget_size(type), '\0');
  H5Aread(attr, type, text.data());
  r.units = text.c_str();
  H5Tclose(type);
  H5Aclose(attr);
  H5Pclose(dcpl);
  H5Sclose(space);
  H5Dclose(set);
  H5Fclose(f);
  return r;
}

TEST(Hdf5Writer, WritesTheSameValuesUncompressedOrCompressed) {
  const fs::path dir = fs::temp_directory_path() / ("rubdyn-h5-" + std::to_string(::getpid()));
  fs::create_directories(dir);
  // A smooth history (compressible in its high bits) over more than one 2048-row chunk.
  Matrix history(5000, 6);
  for (Index i = 0; i < history.rows(); ++i)
    for (Index j = 0; j < history.cols(); ++j)
      history(i, j) = std::sin(1e-3 * static_cast<double>(i * (j + 1))) + 1e-9 * std::cos(i);
  for (int level : {0, 6}) {
    const fs::path file = dir / ("level" + std::to_string(level) + ".h5");
    Hdf5Writer h5(file, level);
    h5.matrix("/probes/node_1/displacement", history, "in", "ux,uy,uz,rx,ry,rz");
    h5.commit();
    const ReadBack r = read_back(file, "/probes/node_1/displacement");
    EXPECT_EQ(r.data, history) << "level " << level;  // bit for bit
    EXPECT_EQ(r.units, "in");
    EXPECT_EQ(r.filters, level == 0 ? 0 : 2) << "level " << level;
  }
  EXPECT_LT(fs::file_size(dir / "level6.h5"), fs::file_size(dir / "level0.h5"));
  EXPECT_THROW(Hdf5Writer(dir / "bad.h5", 10), std::invalid_argument);
  EXPECT_FALSE(fs::exists(dir / "bad.h5"));
  fs::remove_all(dir);
}

}  // namespace
}  // namespace rubdyn
