// The all-DOF history on its way to the disk: the .npy file's header and rows, the run's sink
// (the same rows as in memory, a failing sink stopping the run as failed) and the run-size
// estimate it changes.
#include <gtest/gtest.h>
#include <unistd.h>

#include <cstring>
#include <filesystem>
#include <fstream>
#include <sstream>
#include <stdexcept>
#include <string>

#include "io/detail/npy_writer.hpp"
#include "rubdyn/io/study_reader.hpp"
#include "rubdyn/study/run.hpp"
#include "rubdyn/study/run_size.hpp"

namespace {

namespace fs = std::filesystem;
using namespace rubdyn;

std::string read_file(const fs::path& p) {
  std::ifstream in(p, std::ios::binary);
  std::ostringstream s;
  s << in.rdbuf();
  return s.str();
}

fs::path scratch(const std::string& name) {
  const fs::path dir =
      fs::temp_directory_path() / ("rubdyn-history-" + name + "-" + std::to_string(::getpid()));
  fs::remove_all(dir);
  fs::create_directories(dir);
  return dir;
}

TEST(NpyFile, HeaderIsNumpyFormat1WithTheShapeAndAlignedData) {
  const std::string h = npy_header(20001, 3000);
  ASSERT_EQ(h.size(), 128u);  // a multiple of 64: the data are aligned, as NumPy writes them
  EXPECT_EQ(h.substr(0, 6), "\x93NUMPY");
  EXPECT_EQ(h[6], '\x01');
  EXPECT_EQ(h[7], '\x00');
  EXPECT_EQ(static_cast<unsigned char>(h[8]) + 256 * static_cast<unsigned char>(h[9]), 118);
  EXPECT_EQ(h.substr(10, 66), "{'descr': '<f8', 'fortran_order': False, 'shape': (20001, 3000), }");
  EXPECT_EQ(h.back(), '\n');
  // The largest shapes still fit (the header's size cannot depend on the row count).
  EXPECT_EQ(npy_header(999'999'999'999, 999'999'999).size(), 128u);
}

TEST(NpyFile, RowsAreWrittenInOrderAndTheFileAppearsOnlyAtCommit) {
  const fs::path dir = scratch("rows");
  const fs::path file = dir / "a.npy";
  {
    NpyRowWriter w(file, 3);
    for (int r = 0; r < 100'000; ++r)  // 2.4 MB: the 1 MiB buffer is written out twice
      w.append(Vector::Constant(3, r));
    EXPECT_FALSE(fs::exists(file));
    EXPECT_EQ(w.rows(), 100'000);
    w.commit();
  }
  const std::string bytes = read_file(file);
  ASSERT_EQ(bytes.size(), 128u + 100'000u * 3u * 8u);
  EXPECT_EQ(bytes.substr(0, 128), npy_header(100'000, 3));
  double last[3];
  std::memcpy(last, bytes.data() + bytes.size() - 24, 24);
  EXPECT_EQ(last[0], 99'999.0);
  EXPECT_EQ(last[2], 99'999.0);
  double row1[3];
  std::memcpy(row1, bytes.data() + 128 + 24, 24);
  EXPECT_EQ(row1[1], 1.0);
  fs::remove_all(dir);
}

TEST(NpyFile, AnUncommittedFileLeavesNothingAndAWrongRowIsRefused) {
  const fs::path dir = scratch("uncommitted");
  {
    NpyRowWriter w(dir / "a.npy", 3);
    w.append(Vector::Zero(3));
    EXPECT_THROW(w.append(Vector::Zero(4)), std::invalid_argument);
  }
  EXPECT_TRUE(fs::is_empty(dir));
  fs::remove_all(dir);
}

// Collects what a run streams, failing after `fail_after` rows if set.
class Collect final : public HistorySink {
 public:
  explicit Collect(long fail_after = -1) : fail_after_(fail_after) {}
  void append(const Vector& q) override {
    if (fail_after_ >= 0 && static_cast<long>(rows.size()) == fail_after_)
      throw std::runtime_error("cannot write x.npy: No space left on device");
    rows.push_back(q);
  }
  std::vector<Vector> rows;

 private:
  long fail_after_;
};

Study short_run() {
  Study s = read_study_file(std::string(RUBDYN_EXAMPLES_DIR) + "/blade_out/constant_4000rpm.toml");
  s.transient.duration = 0.01;
  s.transient.record_all_dofs = true;
  return s;
}

TEST(HistorySinkRun, StreamedRowsAreTheRowsHeldInMemory) {
  const Study s = short_run();
  const TransientResult in_memory = run(s);
  Collect sink;
  RunControl control;
  control.all_dofs = &sink;
  const TransientResult streamed = run(s, control);
  EXPECT_EQ(streamed.all_dofs.size(), 0);  // not held as well
  ASSERT_EQ(static_cast<Index>(sink.rows.size()), in_memory.all_dofs.rows());
  for (std::size_t k = 0; k < sink.rows.size(); ++k)
    ASSERT_EQ(sink.rows[k], in_memory.all_dofs.row(static_cast<Index>(k)).transpose()) << k;
  EXPECT_EQ(streamed.time, in_memory.time);
}

TEST(HistorySinkRun, AFailingSinkStopsTheRunAsFailedKeepingTheOtherHistories) {
  const Study s = short_run();  // 201 recorded times (every 5 of 1000 steps)
  Collect sink(50);
  RunControl control;
  control.all_dofs = &sink;
  const TransientResult r = run(s, control);
  EXPECT_EQ(r.status, TransientResult::Status::Failed);
  EXPECT_EQ(r.message,
            "the all-DOF history could not be recorded: cannot write x.npy: No space left on "
            "device");
  EXPECT_EQ(sink.rows.size(), 50u);
  ASSERT_EQ(r.time.size(), 51u);  // the step whose row failed is kept in the other histories
  EXPECT_EQ(r.probe_displacement.front().rows(), 51);
}

TEST(RunSize, CountsTheRecordedTimesValuesAndFiles) {
  Study s = short_run();  // the reference rotor: 6 nodes, 1 probe, 1 support, no interaction
  const RunSizeEstimate streamed = estimate_run_size(s, true);
  EXPECT_EQ(streamed.recorded_times, 201.0);  // 1000 steps, every 5, and the start
  EXPECT_EQ(streamed.values_per_time, 3.0 + 12.0 + 6.0);
  EXPECT_EQ(streamed.all_dofs_per_time, 36.0);
  EXPECT_EQ(streamed.history_bytes, 201.0 * 21.0 * 24.0);
  const RunSizeEstimate held = estimate_run_size(s, false);
  EXPECT_EQ(held.history_bytes, 201.0 * (21.0 + 36.0) * 24.0);
  // probes.csv (time, speed, 7 columns), supports.csv (time, 6): 17 characters a value; the
  // HDF5 file 8 bytes a value; all_dofs.npy 8 bytes a DOF.
  EXPECT_EQ(streamed.output_bytes,
            201.0 * (17.0 * (2.0 + 7.0 + 1.0 + 6.0) + 8.0 * 21.0 + 8.0 * 36.0));
  // Matrices: 5 shaft elements of 12² entries and 2 single-node elements (disk, clamp) of 6².
  EXPECT_EQ(streamed.system_bytes, 80.0 * (5 * 144 + 2 * 36) + 40.0 * 8.0 * 36.0);
  EXPECT_EQ(streamed.memory_bytes(), streamed.history_bytes + streamed.system_bytes);
}

}  // namespace
