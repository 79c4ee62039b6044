// The three kinds of failure rubdyn reports. Programming errors use assert(); everything a user
// can cause is thrown as one of these, with enough context to fix the input.
#pragma once

#include <stdexcept>
#include <string>

namespace rubdyn {

/// Where a value came from in an input file (line and column are 1-based; 0 = unknown).
struct SourceLocation {
  std::string file;
  int line = 0;
  int column = 0;
};

/// Bad user input: names the file, line, column, key and what was expected.
class InputError : public std::runtime_error {
 public:
  InputError(SourceLocation where, std::string key, std::string message);

  const SourceLocation& where() const { return where_; }
  const std::string& key() const { return key_; }
  const std::string& detail() const { return detail_; }

 private:
  SourceLocation where_;
  std::string key_;
  std::string detail_;
};

/// A model that is well-formed but physically unusable (e.g. a DOF without mass or restraint).
class ModelError : public std::runtime_error {
 public:
  using std::runtime_error::runtime_error;
};

/// A numerical procedure that did not converge or met a singular matrix.
class SolverError : public std::runtime_error {
 public:
  using std::runtime_error::runtime_error;
};

}  // namespace rubdyn
