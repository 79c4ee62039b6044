#include "rubdyn/io/sweep_studies.hpp"

#include <fmt/format.h>
#include <toml++/toml.h>
#include <algorithm>
#include <filesystem>
#include <fstream>
#include <sstream>

#include "io/detail/study_document.hpp"
#include "io/detail/study_overrides.hpp"
#include "io/detail/toml_reader.hpp"

namespace rubdyn {
namespace {

namespace fs = std::filesystem;

// The base study's text; a study that cannot be read is an error at the sweep's 'study' key.
std::string read_study_text(const SweepDefinition& sweep) {
  try {
    return read_input_file(sweep.study_path);
  } catch (const InputError& e) {
    throw InputError(sweep.study_where, "study",
                     fmt::format("cannot read the study {}: {}", sweep.study_path, e.detail()));
  }
}

[[noreturn]] void blame(const SweepDefinition& sweep, std::size_t parameter,
                        const std::string& label, const std::vector<double>& values,
                        const std::string& message) {
  const SweepParameter& p = sweep.parameters[parameter];
  throw InputError(p.where, "",
                   fmt::format("parameter \"{}\" ({}, value {}): {}", p.path, label,
                               values[parameter], message));
}

// Which parameter a reader error at `key` is about: the one at that key, or below the table the
// error is at (e.g. "give exactly one of 'rpm' and 'rad_s'" at 'speed' after setting speed.rpm);
// the longest match wins. −1 if none.
int culprit(const std::vector<std::string>& canonical, const std::string& key) {
  int best = -1;
  std::size_t best_length = 0;
  for (std::size_t k = 0; k < canonical.size(); ++k) {
    const std::string& path = canonical[k];
    const bool at = path == key;
    const bool below = !key.empty() && path.size() > key.size() &&
                       path.compare(0, key.size(), key) == 0 &&
                       (path[key.size()] == '.' || path[key.size()] == '[');
    const std::size_t length = at ? path.size() + 1 : below ? key.size() : 0;
    if (length > best_length) {
      best = static_cast<int>(k);
      best_length = length;
    }
  }
  return best;
}

// The base study with `values` set at the parameters' paths, read by the strict reader; errors
// name `label` ("case 3") and the parameter they are about.
Study study_with(const SweepDefinition& sweep, const SweepInputs& inputs,
                 const std::vector<double>& values, const std::string& label) {
  TomlDocument doc = TomlDocument::from_string(inputs.study_text, sweep.study_path);
  std::vector<std::string> canonical;
  for (std::size_t k = 0; k < sweep.parameters.size(); ++k) {
    try {
      canonical.push_back(
          set_number_at_path(doc.mutable_root(), sweep.parameters[k].path, values[k]));
    } catch (const InputError& e) {
      blame(sweep, k, label, values, e.detail());
    }
  }
  try {
    return read_study_document(doc);
  } catch (const std::exception& e) {
    const auto* input = dynamic_cast<const InputError*>(&e);
    const int k = culprit(canonical, input ? input->key() : std::string());
    if (k >= 0) blame(sweep, static_cast<std::size_t>(k), label, values, e.what());
    std::string text;
    for (std::size_t j = 0; j < sweep.parameters.size(); ++j)
      text += fmt::format("{}{} = {}", j ? ", " : "", sweep.parameters[j].path, values[j]);
    throw InputError(sweep.parameters.front().where, "",
                     fmt::format("{} ({}): {}", label, text, e.what()));
  }
}

}  // namespace

SweepInputs read_sweep_inputs(const SweepDefinition& sweep) {
  SweepInputs in;
  in.study_text = read_study_text(sweep);
  const TomlDocument doc = TomlDocument::from_string(in.study_text, sweep.study_path);
  if (const toml::node* file = doc.root().at_path("model.file").node(); file && file->is_string()) {
    fs::path model = file->value<std::string>().value();
    if (model.is_relative()) model = fs::path(sweep.study_path).parent_path() / model;
    std::ifstream m(model, std::ios::binary);
    std::ostringstream text;
    text << m.rdbuf();  // a missing model file is the study reader's error to report
    in.model_text = text.str();
  }
  return in;
}

std::vector<Study> sweep_case_studies(const SweepDefinition& sweep, const SweepInputs& inputs) {
  check_cases(sweep);
  std::vector<Study> studies;
  studies.reserve(sweep.cases.size());
  for (std::size_t c = 0; c < sweep.cases.size(); ++c)
    studies.push_back(study_with(sweep, inputs, sweep.cases[c], fmt::format("case {}", c)));
  return studies;
}

CaseStudy file_case_study(const SweepDefinition& sweep, const SweepInputs& inputs) {
  check_cases(sweep);
  return [sweep, inputs](const std::vector<double>& values) {
    if (values.size() != sweep.parameters.size())
      throw InputError({sweep.path, 0, 0}, "",
                       fmt::format("expected {} values (one per parameter), got {}",
                                   sweep.parameters.size(), values.size()));
    const auto c = std::find(sweep.cases.begin(), sweep.cases.end(), values);
    const std::string label = c == sweep.cases.end()
                                  ? std::string("a point between cases")
                                  : fmt::format("case {}", c - sweep.cases.begin());
    return study_with(sweep, inputs, values, label);
  };
}

}  // namespace rubdyn
