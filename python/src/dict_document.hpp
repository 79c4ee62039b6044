// Python dictionaries as TOML documents: a model or study built in Python is read by the same
// readers, with the same keys, checks and messages, as a file. Values are data only: numbers,
// booleans, strings, lists (numpy arrays too) and dictionaries; None leaves a key out.
#pragma once

#include <pybind11/pybind11.h>

#include <string>

#include "io/detail/toml_reader.hpp"

namespace rubdyn::python {

/// The document of `dict`; `source` names it in error messages ("<model built in Python>").
/// Raises TypeError (naming the key path) for a value of another type.
TomlDocument document_from_dict(const pybind11::dict& dict, std::string source);

}  // namespace rubdyn::python
