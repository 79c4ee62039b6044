// The study reader on an already parsed document (private: toml++ types stay inside rubdyn::io):
// a sweep sets its values in the base study's tree and reads it with this.
#pragma once

#include "io/detail/toml_reader.hpp"
#include "rubdyn/study/study.hpp"

namespace rubdyn {

/// Reads a study from a parsed (possibly modified) document: its source name names the file in
/// errors and is the base of a relative `[model] file` path.
Study read_study_document(const TomlDocument& document);

/// The same for a document without a [model] table, on the model given (the Python module's
/// studies built in code). The study's path is empty; its title defaults to "".
Study read_study_document(const TomlDocument& document, std::shared_ptr<const RotorModel> model);

}  // namespace rubdyn
