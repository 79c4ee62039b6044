// The three kinds of failure rubdyn reports. Everything a user can cause is thrown as one of
// these, with enough context to fix the input; the checks at the library's boundary (sizes,
// ranges) are always on, also in release builds.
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

/// A failure at one trial state that a shorter step may avoid: a force element or system that
/// cannot evaluate there (the state lies outside the range its law holds in, e.g. a step too
/// large for a contact) throws this, and the time integrator rejects the step and retries it
/// shorter, as it does when Newton's method fails or a residual is not finite. Every other
/// exception from a force element or system ends the integration and propagates.
class RecoverableError : public SolverError {
 public:
  using SolverError::SolverError;
};

}  // namespace rubdyn
