// Newton's method for R(x) = 0, shared by the static equilibrium and the steady rub: the caller
// gives the residual (and the force scale it is small against) and the Newton step; the loop,
// the convergence test, the optional backtracking and the failure reports live here. The time
// integrator keeps its own iteration: there the unknowns update with the scheme's α-terms and
// the iteration matrix is factorised once and reused across steps.
#pragma once

#include <functional>

#include "rubdyn/core/types.hpp"

namespace rubdyn {

struct NewtonOptions {
  int max_steps = 50;        ///< Newton steps before giving up
  double tolerance = 1e-10;  ///< converged when max|R| ≤ tolerance · scale
  /// Take at least one step even if the start already satisfies the test (the start may be a
  /// guess whose residual scale is not yet known, as q = 0 for a static solve).
  bool at_least_one_step = false;
  /// Halve a step while it does not reduce max|R|, down to 1e-3 of it (for piecewise smooth
  /// laws such as contact).
  bool backtracking = false;
};

struct NewtonFunctions {
  /// R(x) into `r`; returns the scale max|R| is measured against (> 0).
  std::function<double(const Vector& x, Vector& r)> residual;
  /// The Newton step dx = −J(x)⁻¹ R at the last x given to `residual`; false if J is singular
  /// (a step that comes out non-finite is reported as NonFinite).
  std::function<bool(const Vector& x, const Vector& r, Vector& dx)> step;
};

struct NewtonResult {
  /// Singular: the step could not be solved; NonFinite: the residual or the step is not finite.
  enum class Status { Converged, NotConverged, Singular, NonFinite };
  Status status = Status::NotConverged;
  Vector x;  ///< the last iterate
  Vector r;  ///< its residual
  int steps = 0;
  double relative_residual = 0;  ///< max|R| / scale at x
};

/// Iterates from `x`. A non-finite residual never passes the test. Never throws for a problem
/// that does not converge: the status says so and the caller words the error.
NewtonResult newton_solve(Vector x, const NewtonFunctions& functions, const NewtonOptions& options);

}  // namespace rubdyn
