// Writes a transient run's results into a folder: probes.csv, supports.csv, transient.h5,
// all_dofs.npy (with [output] all_dofs), pictures (displacement vs time, orbits) and
// summary.json — the summary last, so a folder with a summary is complete; every file goes
// through a temporary name.
#pragma once

#include <filesystem>
#include <memory>
#include <nlohmann/json.hpp>

#include "rubdyn/analysis/transient_analysis.hpp"
#include "rubdyn/analysis/transient_metrics.hpp"  // probe_peaks
#include "rubdyn/io/picture_style.hpp"
#include "rubdyn/io/study_reader.hpp"

namespace rubdyn {

nlohmann::json transient_summary(const Study& study, const TransientResult& result);

/// Writes the pictures only (displacement, orbit and, with interactions, contact) into `dir`.
/// Throws std::runtime_error if gnuplot fails.
void write_transient_pictures(const Study& study, const TransientResult& result,
                              const std::filesystem::path& dir, PictureStyle style = {});

/// Writes probes.csv, supports.csv and (with interactions) interactions.csv into `dir`, in the
/// layout of write_transient_outputs.
void write_transient_csv(const Study& study, const TransientResult& result,
                         const std::filesystem::path& dir);

/// Writes the HDF5 file of write_transient_outputs (transient.h5's layout) to `file`; returns
/// false, writing nothing, if rubdyn was built without HDF5.
bool write_transient_hdf5(const Study& study, const TransientResult& result,
                          const std::filesystem::path& file);

class NpyRowWriter;
class PictureBatch;

/// A run's output folder, made ready before the run so that the all-DOF history can be
/// streamed to all_dofs.npy as it is recorded (never held in memory) and the rest written at
/// the end. The constructor removes an earlier run's outputs from `dir`.
class TransientOutputFolder {
 public:
  /// Throws std::runtime_error if `dir` cannot be made or all_dofs.npy cannot be started.
  /// `study` must outlive the folder object.
  TransientOutputFolder(const Study& study, std::filesystem::path dir);
  ~TransientOutputFolder();
  TransientOutputFolder(const TransientOutputFolder&) = delete;
  TransientOutputFolder& operator=(const TransientOutputFolder&) = delete;

  /// For RunControl::all_dofs: all_dofs.npy's rows; nullptr if the study does not record all
  /// DOFs.
  HistorySink* all_dofs();
  /// Starts gnuplot now, before the run, so that its start (about 60 ms for pngcairo's fonts)
  /// overlaps the run; write() then hands it the pictures. Optional.
  void start_pictures();

  struct WriteOptions {
    bool pictures = true;  ///< false: no gnuplot run (the summary says the pictures were not asked)
  };

  /// Writes all outputs; all_dofs.npy from the stream if the run used it, else from
  /// result.all_dofs. Pictures are skipped (with the reason in the summary) if gnuplot fails,
  /// transient.h5 (the summary says so) if rubdyn was built without HDF5. Once only.
  void write(const TransientResult& result, WriteOptions options);
  void write(const TransientResult& result) { write(result, WriteOptions{}); }

 private:
  const Study& study_;
  std::filesystem::path dir_;
  std::unique_ptr<NpyRowWriter> all_dofs_;
  std::unique_ptr<PictureBatch> pictures_;  // started early by start_pictures()
};

/// The same as TransientOutputFolder(study, dir).write(result).
void write_transient_outputs(const Study& study, const TransientResult& result,
                             const std::filesystem::path& dir);

}  // namespace rubdyn
