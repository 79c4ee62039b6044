// The results table of a parameter sweep: one row per case (a SweepRecord of study/sweep.hpp)
// with its id, the parameter values, the status, the scalar metrics and a message. Rows are CSV
// lines that read back exactly (numbers in their shortest round-trip form), so a table merged
// from journals equals one written at once.
#pragma once

#include <string>
#include <string_view>
#include <vector>

#include "rubdyn/study/sweep.hpp"

namespace rubdyn {

/// "case,<parameter paths>,status,<metrics>,message", each metric's name followed by its unit in
/// `units` (`max_radial_displacement_in`, `max_contact_force_N`; none for counts and ratios), as
/// every rubdyn table names its columns. Parameters are in the study's own units.
std::string sweep_csv_header(const std::vector<std::string>& parameter_paths, UnitSystem units);
/// The column names without units: what a sweep's fingerprint is made of.
std::string sweep_column_names(const std::vector<std::string>& parameter_paths);
/// A record as one CSV line (no newline); the message is quoted and its line breaks become spaces.
std::string sweep_csv_line(const SweepRecord& record);
/// Reads a line written by sweep_csv_line; throws InputError if it is not one.
SweepRecord parse_sweep_csv_line(std::string_view line, std::size_t parameter_count);

/// A number as written in the tables: shortest round-trip form, empty for NaN.
std::string table_number(double value);

/// A CSV field in double quotes: inner quotes doubled, line breaks turned into spaces.
std::string csv_field(std::string_view text);

}  // namespace rubdyn
