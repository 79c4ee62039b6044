// The study of every case of a sweep file: the base study file with the case's values written
// in at the parameters' key paths and read again by the strict study reader, so every key of the
// file (the model's too) can be varied. All cases are built before any runs, so a bad path or
// value stops the sweep before it starts.
#pragma once

#include <string>
#include <vector>

#include "rubdyn/io/study_reader.hpp"
#include "rubdyn/io/sweep_reader.hpp"

namespace rubdyn {

/// The base study's text and, if it names a model file, that file's text: what, besides the
/// case table, the results of a sweep depend on (sweep_journal.hpp fingerprints them).
struct SweepInputs {
  std::string study_text;
  std::string model_text;
};
SweepInputs read_sweep_inputs(const SweepDefinition& sweep);

/// One Study per case, in case order. The first error is an InputError at the parameter in the
/// sweep file: `sweep.toml:L:C: parameter "damping.gg" (case 3, value 0.02): <the reader's
/// message>`. When the reader's message cannot be pinned on one parameter, it names the case's
/// values instead and points at the first parameter.
std::vector<Study> sweep_case_studies(const SweepDefinition& sweep, const SweepInputs& inputs);

/// The same for any values of the parameters (a case's, or a point between cases, as a stability
/// map's bisection needs): a CaseStudy (study/sweep.hpp) over the sweep file's base study.
CaseStudy file_case_study(const SweepDefinition& sweep, const SweepInputs& inputs);

}  // namespace rubdyn
