// Reads a sweep file (TOML): a base study and the parameters to vary — value lists or ranges
// combined as a grid or zipped, or Monte Carlo draws — with what to keep and plot. Keys:
// docs/input.md §4. Errors name file, line, column and key, as for studies.
#pragma once

#include <cstdint>
#include <optional>
#include <string>
#include <string_view>
#include <vector>

#include "rubdyn/analysis/sweep_design.hpp"
#include "rubdyn/core/error.hpp"

namespace rubdyn {

struct SweepParameter {
  std::string path;                ///< key path in the study (study_overrides.hpp), as written
  SourceLocation where;            ///< its [[parameter]] table in the sweep file
  std::optional<double> min, max;  ///< bounds every case value must respect
};

struct SweepPlot {
  std::string x;       ///< a parameter path
  std::string y;       ///< a metric name (sweep_table.hpp)
  std::string curves;  ///< a parameter path: one curve per value; empty for one curve
  bool log_x = false, log_y = false;
  std::string name;  ///< file name without extension
};

struct SweepDefinition {
  std::string path;        ///< the sweep file as given
  std::string title;       ///< default: the file's stem
  std::string study_path;  ///< the base study, resolved against the sweep file's folder
  enum class Design { Grid, Zip, MonteCarlo };
  Design design = Design::Grid;
  int samples = 0;         ///< Monte Carlo only
  std::uint64_t seed = 0;  ///< Monte Carlo only
  std::vector<SweepParameter> parameters;
  CaseTable cases;                          ///< one row per case (id = row, from 0)
  std::vector<std::size_t> keep_histories;  ///< case ids whose full outputs are written
  std::vector<SweepPlot> plots;
};

/// "grid", "zip" or "monte_carlo".
std::string_view to_string(SweepDefinition::Design design);

SweepDefinition read_sweep_file(const std::string& path);
SweepDefinition read_sweep_string(std::string_view text, std::string source_name);

/// True if the TOML file looks like a sweep (a top-level `study` string and [[parameter]]).
bool is_sweep_file(const std::string& path);

/// Largest number of cases a sweep may have.
inline constexpr std::size_t kMaxSweepCases = 100000;

}  // namespace rubdyn
