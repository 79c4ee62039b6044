// The HDF5 writer of a build without HDF5 (RUBDYN_WITH_HDF5=OFF): it cannot open a file.
#include "io/detail/hdf5_writer.hpp"

#include <stdexcept>
#include <string>

namespace rubdyn {

bool hdf5_writer_available() { return false; }

Hdf5Writer::Hdf5Writer(const std::filesystem::path& path, int) {
  throw std::runtime_error("cannot write " + path.string() +
                           ": rubdyn was built without HDF5 (RUBDYN_WITH_HDF5=OFF)");
}

Hdf5Writer::~Hdf5Writer() = default;

void Hdf5Writer::matrix(const std::string&, const Matrix&, const std::string&, const std::string&) {
}
void Hdf5Writer::vector(const std::string&, const std::vector<double>&, const std::string&) {}
void Hdf5Writer::strings(const std::string&, const std::vector<std::string>&) {}
void Hdf5Writer::attribute(const std::string&, const std::string&, const std::string&) {}
void Hdf5Writer::commit() {}

}  // namespace rubdyn
