// A checked claim of the paper or of a published verification case: what it says, how rubdyn
// measures it, the numbers, the reference and the verdict. The validation tests assert `passed`
// and `rubdyn validate` reports it (docs/input.md §6.10).
#pragma once

#include <filesystem>
#include <optional>
#include <string>
#include <vector>

namespace rubdyn::validation {

/// Where the inputs are and where pictures go.
struct ValidationInputs {
  std::filesystem::path examples;         ///< the source tree's examples/ (committed studies)
  std::filesystem::path reference_cases;  ///< tests/data/reference_cases (published values)
  /// The report's folder: pictures are written to `report/figures/<stem>/`. None: no pictures.
  std::optional<std::filesystem::path> report;
};

/// Whether the paper's claim holds for our stand-in rotor. A claim known not to hold is reported
/// as such with its hinge; its check then tests our measured finding instead.
enum class ClaimStatus { Reproduced, NotReproduced };

struct ClaimNumber {
  std::string name;
  double value = 0;
  std::string unit;  ///< empty: dimensionless
};

struct ClaimResult {
  std::string id;       ///< e.g. "fig3-rings-follow-gap"
  std::string figure;   ///< the paper's figure ("3", "7-8") or the verification case
  std::string claim;    ///< the paper's words (or the published statement)
  std::string measure;  ///< how rubdyn measures it
  std::vector<ClaimNumber> numbers;
  std::string ours;       ///< the key numbers, short, for tables
  std::string reference;  ///< the paper's number or the closed form
  ClaimStatus status = ClaimStatus::Reproduced;
  bool passed = false;                ///< the check (the test's assertions) holds
  std::string note;                   ///< the hinge or threshold when the claim does not hold
  std::vector<std::string> pictures;  ///< relative to the report's folder
};

const char* to_string(ClaimStatus status);

/// "reproduced", "not reproduced" or, if the check fails, "FAILED check".
std::string verdict(const ClaimResult& claim);

/// For a claim expected to hold: reproduced if and only if its check passes.
ClaimStatus status_of(bool passed);

}  // namespace rubdyn::validation
