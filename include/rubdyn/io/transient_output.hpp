// Writes a transient run's results into a folder: probes.csv, supports.csv, transient.h5,
// pictures (displacement vs time, orbits) and summary.json — the summary last, so a folder with a
// summary is complete; every file goes through a temporary name.
#pragma once

#include <filesystem>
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

/// Writes all outputs; pictures are skipped (with the reason in the summary) if gnuplot fails,
/// transient.h5 (the summary says so) if rubdyn was built without HDF5.
void write_transient_outputs(const Study& study, const TransientResult& result,
                             const std::filesystem::path& dir);

}  // namespace rubdyn
