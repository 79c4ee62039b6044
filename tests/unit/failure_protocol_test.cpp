// The failure protocol between a system and the time integrator (solvers/second_order_system.hpp):
// a RecoverableError at a trial state rejects the step, which is retried shorter; any other
// exception ends the integration and propagates.
#include <gtest/gtest.h>

#include <cmath>
#include <stdexcept>

#include "rubdyn/core/error.hpp"
#include "rubdyn/solvers/generalized_alpha.hpp"
#include "support/test_systems.hpp"

namespace rubdyn {
namespace {

// A Duffing oscillator whose force law refuses trial states in a window of time until it has
// refused `refusals` of them (the window stands for a contact a long step jumps across).
class RefusingSystem final : public SecondOrderSystem {
 public:
  RefusingSystem(const SecondOrderSystem& inner, int refusals, bool recoverable)
      : inner_(inner), refusals_(refusals), recoverable_(recoverable) {}
  Index size() const override { return inner_.size(); }
  const SparseMatrix& mass() const override { return inner_.mass(); }
  const SparseMatrix& damping() const override { return inner_.damping(); }
  const SparseMatrix& varying_damping() const override { return inner_.varying_damping(); }
  const SparseMatrix& stiffness() const override { return inner_.stiffness(); }
  const SparseMatrix& varying_stiffness() const override { return inner_.varying_stiffness(); }
  double damping_scale(double t) const override { return inner_.damping_scale(t); }
  double stiffness_scale(double t) const override { return inner_.stiffness_scale(t); }
  void external_force(double t, Vector& f) const override { inner_.external_force(t, f); }
  bool add_nonlinear_force(double t, const Vector& q, const Vector& qdot, Vector& f,
                           NonlinearTangent* tangent) const override {
    if (t > 0.30 && t < 0.31 && refused_ < refusals_) {
      ++refused_;
      if (recoverable_) throw RecoverableError("the contact law cannot take this state");
      throw std::runtime_error("a broken force element");
    }
    return inner_.add_nonlinear_force(t, q, qdot, f, tangent);
  }
  bool nonlinear() const override { return true; }
  std::vector<std::pair<Index, Index>> nonlinear_pattern() const override {
    return inner_.nonlinear_pattern();
  }
  std::vector<double> breakpoints() const override { return {}; }
  int refused() const { return refused_; }

 private:
  const SecondOrderSystem& inner_;
  int refusals_;
  bool recoverable_;
  mutable int refused_ = 0;  // a test double's own count, not physics
};

const test::MatrixSystem kDuffing(Matrix::Constant(1, 1, 1.0), Matrix::Constant(1, 1, 0.1),
                                  Matrix::Constant(1, 1, 100.0), {}, 1e4);

IntegrationReport integrate(const SecondOrderSystem& system, IntegratorState& state) {
  StepControl control;
  control.time_step = 1e-3;
  GeneralizedAlphaIntegrator integrator(system, TimeScheme::newmark_average_acceleration(),
                                        control);
  Vector q0(1), v0 = Vector::Zero(1);
  q0[0] = 0.1;
  state = integrator.initial_state(0.0, q0, v0);
  return integrator.integrate(state, 0.5, [](const IntegratorState&) { return true; });
}

TEST(FailureProtocol, ARecoverableErrorRejectsTheStepAndTheRunGoesOn) {
  const RefusingSystem refusing(kDuffing, 3, true);
  IntegratorState state, reference;
  const IntegrationReport r = integrate(refusing, state);
  ASSERT_EQ(r.status, IntegrationReport::Status::Completed) << r.message;
  EXPECT_EQ(refusing.refused(), 3);
  EXPECT_GE(r.stats.rejected_steps, 1);
  EXPECT_DOUBLE_EQ(state.time, 0.5);
  // The halved steps are second-order accurate too: the end state stays within the error of the
  // 1 ms steps (|q| ≈ 0.1, phase error of order (ωh)²/12 ≈ 1e-5 per radian).
  ASSERT_EQ(integrate(kDuffing, reference).status, IntegrationReport::Status::Completed);
  EXPECT_NEAR(state.q[0], reference.q[0], 1e-4);
}

TEST(FailureProtocol, TooManyRecoverableErrorsFailWithTheReason) {
  const RefusingSystem refusing(kDuffing, 1000, true);
  IntegratorState state;
  const IntegrationReport r = integrate(refusing, state);
  EXPECT_EQ(r.status, IntegrationReport::Status::Failed);
  EXPECT_NE(r.message.find("the contact law cannot take this state"), std::string::npos)
      << r.message;
  EXPECT_LT(state.time, 0.31);  // the last accepted step is kept
}

TEST(FailureProtocol, AnyOtherExceptionPropagates) {
  const RefusingSystem broken(kDuffing, 1, false);
  IntegratorState state;
  EXPECT_THROW(integrate(broken, state), std::runtime_error);
}

}  // namespace
}  // namespace rubdyn
