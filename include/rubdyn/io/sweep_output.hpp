// The files of a finished (or stopped) sweep, besides its journals: cases.csv (the case table,
// written before any case runs), results.csv (every recorded case, sorted by id), results.h5,
// the pictures of the [[plot]] tables and summary.json. Every file goes through a temporary
// name; summary.json is written last, so a folder with a summary is complete.
#pragma once

#include <filesystem>
#include <map>
#include <nlohmann/json.hpp>
#include <string>

#include "rubdyn/core/units.hpp"
#include "rubdyn/io/sweep_reader.hpp"
#include "rubdyn/io/sweep_table.hpp"

namespace rubdyn {

/// Everything the output files say about the sweep besides its records.
struct SweepOutputContext {
  const SweepDefinition* sweep = nullptr;
  std::string fingerprint;
  UnitSystem units = UnitSystem::SI;
  double wall_time = 0;  ///< s, of this invocation
};

/// cases.csv: the preamble, then "case,<parameter paths>" and one row per case.
void write_cases_csv(const std::filesystem::path& dir, const SweepOutputContext& context);

/// results.csv: the preamble, the column header and the records sorted by case id (it replaces
/// the journal results.csv of a single process, which holds the same rows in finishing order).
void write_results_csv(const std::filesystem::path& dir, const SweepOutputContext& context,
                       const std::map<std::size_t, SweepRecord>& records);

/// results.h5: /case, /parameters (columns = paths), /status and /message (strings), and
/// /metrics/<name> with a `units` attribute each; NaN where a case has no value. Returns false
/// (and writes nothing) when rubdyn was built without HDF5 (RUBDYN_WITH_HDF5=OFF).
bool write_results_h5(const std::filesystem::path& dir, const SweepOutputContext& context,
                      const std::map<std::size_t, SweepRecord>& records);

/// One picture (PNG and SVG) per [[plot]]: the metric against the x parameter, one curve per
/// value of the `curves` parameter; cases that did not complete are drawn as crosses. Returns
/// the error of each picture that could not be made (gnuplot missing or failing), by name.
std::map<std::string, std::string> write_sweep_plots(
    const std::filesystem::path& dir, const SweepOutputContext& context,
    const std::map<std::size_t, SweepRecord>& records);

/// summary.json's content: counts by status, the failed cases with their messages, units.
nlohmann::json sweep_summary(const SweepOutputContext& context,
                             const std::map<std::size_t, SweepRecord>& records);

}  // namespace rubdyn
