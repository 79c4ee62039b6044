#include "rubdyn/solvers/newton.hpp"

namespace rubdyn {
namespace {

double max_abs(const Vector& v) { return v.size() == 0 ? 0.0 : v.cwiseAbs().maxCoeff(); }

}  // namespace

NewtonResult newton_solve(Vector x, const NewtonFunctions& functions,
                          const NewtonOptions& options) {
  NewtonResult out;
  Vector r, dx, trial_x, trial_r;
  double scale = functions.residual(x, r);
  for (int step = 0;; ++step) {
    out.relative_residual = max_abs(r) / scale;
    // Written so that NaN is not converged.
    if ((step > 0 || !options.at_least_one_step) && max_abs(r) <= options.tolerance * scale) {
      out.status = NewtonResult::Status::Converged;
      break;
    }
    if (step == options.max_steps) break;
    if (!r.allFinite()) {
      out.status = NewtonResult::Status::NonFinite;
      break;
    }
    if (!functions.step(x, r, dx)) {
      out.status = NewtonResult::Status::Singular;
      break;
    }
    if (!dx.allFinite()) {
      out.status = NewtonResult::Status::NonFinite;
      break;
    }
    ++out.steps;
    if (!options.backtracking) {
      x += dx;
      scale = functions.residual(x, r);
      continue;
    }
    // The last trial evaluated is the one taken, so `residual` was last called at the new x.
    double length = 1.0;
    trial_x = x + dx;
    double trial_scale = functions.residual(trial_x, trial_r);
    while (!(max_abs(trial_r) <= max_abs(r)) && length > 1e-3) {
      length *= 0.5;
      trial_x = x + length * dx;
      trial_scale = functions.residual(trial_x, trial_r);
    }
    x = trial_x;
    r = trial_r;
    scale = trial_scale;
  }
  out.x = std::move(x);
  out.r = std::move(r);
  return out;
}

}  // namespace rubdyn
