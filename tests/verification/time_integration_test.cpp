// Time integrators: convergence order on a problem with a known solution, energy conservation of
// the average-acceleration rule, high-frequency dissipation of HHT-α and generalized-α, Newton on a
// nonlinear (Duffing) problem, adaptive stepping, and a speed that changes at every step solved
// as exactly as with a new factorisation per step. The same checks run for every scheme.
#include <gtest/gtest.h>

#include <Eigen/LU>
#include <cmath>

#include "rubdyn/solvers/generalized_alpha.hpp"
#include "support/test_systems.hpp"

namespace rubdyn {
namespace {

// Damped oscillator m q̈ + c q̇ + k q = F cos(w t), q(0) = q̇(0) = 0, solved in closed form.
struct ForcedOscillator {
  double m = 2.0, c = 0.3, k = 50.0, F = 1.5, w = 3.0;

  double exact(double t) const {
    const double wn = std::sqrt(k / m), zeta = c / (2 * std::sqrt(k * m));
    const double wd = wn * std::sqrt(1 - zeta * zeta);
    // Particular: X cos(wt − φ).
    const double den = std::hypot(k - m * w * w, c * w);
    const double X = F / den, phi = std::atan2(c * w, k - m * w * w);
    // Homogeneous part e^{−ζωn t}(A cos ωd t + B sin ωd t) cancels q(0) and q̇(0).
    const double A = -X * std::cos(phi);
    const double B = (-X * w * std::sin(phi) + zeta * wn * A) / wd;
    return X * std::cos(w * t - phi) +
           std::exp(-zeta * wn * t) * (A * std::cos(wd * t) + B * std::sin(wd * t));
  }

  test::MatrixSystem system() const {
    const double F0 = F, w0 = w;
    return test::MatrixSystem(Matrix::Constant(1, 1, m), Matrix::Constant(1, 1, c),
                              Matrix::Constant(1, 1, k),
                              [F0, w0](double t, Vector& f) { f[0] = F0 * std::cos(w0 * t); });
  }
};

double final_error(const TimeScheme& scheme, double h, double T) {
  const ForcedOscillator osc;
  const test::MatrixSystem sys = osc.system();
  StepControl control;
  control.time_step = h;
  GeneralizedAlphaIntegrator integrator(sys, scheme, control);
  IntegratorState s = integrator.initial_state(0.0, Vector::Zero(1), Vector::Zero(1));
  const IntegrationReport rep =
      integrator.integrate(s, T, [](const IntegratorState&) { return true; });
  EXPECT_EQ(rep.status, IntegrationReport::Status::Completed);
  EXPECT_NEAR(s.time, T, 1e-12);
  return std::abs(s.q[0] - osc.exact(T));
}

class EveryScheme : public ::testing::TestWithParam<TimeScheme> {};

}  // namespace

void PrintTo(const TimeScheme& scheme, std::ostream* os) { *os << scheme.name; }

namespace {

TEST_P(EveryScheme, SecondOrderConvergence) {
  // Errors at T = 2 s for h = T/100 … T/800 (ωn h ≤ 0.1, well in the asymptotic range); the
  // observed order log2(e(h)/e(h/2)) must be 2 ± 0.1 (the schemes are second order).
  std::vector<double> e;
  for (int n : {100, 200, 400, 800}) e.push_back(final_error(GetParam(), 2.0 / n, 2.0));
  for (std::size_t i = 0; i + 1 < e.size(); ++i) {
    const double order = std::log2(e[i] / e[i + 1]);
    EXPECT_NEAR(order, 2.0, 0.1) << GetParam().name << " h = 2/" << (100 << i) << " e = " << e[i];
  }
}

TEST_P(EveryScheme, NonlinearDuffingConvergesSecondOrderWithNewton) {
  // m q̈ + k q + k₃ q³ = 0 from q₀ = 0.5 (the cubic term is 40 % of the linear one there):
  // reference solution with h/32; the observed order must be 2 ± 0.15 and Newton must iterate.
  const double m = 1.0, k = 10.0, k3 = 16.0, T = 3.0;
  auto run = [&](double h, IntegrationStats* stats) {
    test::MatrixSystem sys(Matrix::Constant(1, 1, m), Matrix::Zero(1, 1), Matrix::Constant(1, 1, k),
                           {}, k3);
    StepControl control;
    control.time_step = h;
    control.newton_tolerance = 1e-12;
    GeneralizedAlphaIntegrator integrator(sys, GetParam(), control);
    IntegratorState s = integrator.initial_state(0.0, Vector::Constant(1, 0.5), Vector::Zero(1));
    const IntegrationReport rep =
        integrator.integrate(s, T, [](const IntegratorState&) { return true; });
    if (stats) *stats = rep.stats;
    return s.q[0];
  };
  IntegrationStats stats;
  const double reference = run(0.01 / 32, nullptr);
  const double e1 = std::abs(run(0.01, &stats) - reference),
               e2 = std::abs(run(0.005, nullptr) - reference);
  EXPECT_NEAR(std::log2(e1 / e2), 2.0, 0.15) << e1 << " " << e2;
  // A linear problem is done in one solve per step; here nearly every step needs two or more.
  EXPECT_GT(stats.newton_iterations, 1.5 * stats.steps);
}

TEST(AverageAcceleration, ALinearStepForTheAccelerationEqualsNewtonsStepOnTheDisplacement) {
  // A linear system under Newmark is stepped for a₁ directly (three products a step); any other
  // system by Newton on q₁ from the constant-acceleration predictor. The same oscillator made
  // "nonlinear" by a cubic term of 1e-300 (below rounding at |q| < 1) takes Newton's path; both
  // are one exact solve of the same linear equations, so they agree to rounding: 1e-12 of the
  // amplitude after 200 steps (each step's rounding, ~1e-16, carried by a neutrally stable rule).
  const ForcedOscillator osc;
  auto run = [&](double k3) {
    const double F0 = osc.F, w0 = osc.w;
    const test::MatrixSystem sys(
        Matrix::Constant(1, 1, osc.m), Matrix::Constant(1, 1, osc.c), Matrix::Constant(1, 1, osc.k),
        [F0, w0](double t, Vector& f) { f[0] = F0 * std::cos(w0 * t); }, k3);
    StepControl control;
    control.time_step = 0.01;
    GeneralizedAlphaIntegrator integrator(sys, TimeScheme::newmark_average_acceleration(), control);
    IntegratorState s = integrator.initial_state(0.0, Vector::Zero(1), Vector::Zero(1));
    std::vector<double> q;
    const IntegrationReport rep = integrator.integrate(s, 2.0, [&](const IntegratorState& x) {
      q.push_back(x.q[0]);
      return true;
    });
    EXPECT_EQ(rep.status, IntegrationReport::Status::Completed);
    EXPECT_EQ(rep.stats.newton_iterations, rep.stats.steps);  // one solve a step on both paths
    return q;
  };
  const std::vector<double> direct = run(0.0), newton = run(1e-300);
  ASSERT_EQ(direct.size(), newton.size());
  double amplitude = 0, difference = 0;
  for (std::size_t i = 0; i < direct.size(); ++i) {
    amplitude = std::max(amplitude, std::abs(direct[i]));
    difference = std::max(difference, std::abs(direct[i] - newton[i]));
  }
  EXPECT_GT(amplitude, 0.01);
  EXPECT_LT(difference, 1e-12 * amplitude);
}

INSTANTIATE_TEST_SUITE_P(Schemes, EveryScheme,
                         ::testing::Values(TimeScheme::newmark_average_acceleration(),
                                           TimeScheme::hht(-0.1),
                                           TimeScheme::generalized_alpha(0.8)),
                         [](const auto& info) {
                           std::string n = info.param.name;
                           for (char& c : n)
                             if (c == '-') c = '_';
                           return n;
                         });

// Two uncoupled oscillators, ω₁ = 1 and ω₂ = 1000 rad/s, started on both modes.
Matrix two_modes_k() { return Eigen::Vector2d(1.0, 1e6).asDiagonal(); }

double mode_energy(const IntegratorState& s, int i, const Matrix& k) {
  return 0.5 * s.v[i] * s.v[i] + 0.5 * k(i, i) * s.q[i] * s.q[i];
}

TEST(AverageAcceleration, ConservesEnergyOfUndampedFreeVibration) {
  // The trapezoidal rule preserves quadratic invariants of linear systems: the energy of each
  // mode is constant to round-off (1e-12 relative) even at ω h = 10 for the stiff one.
  const Matrix k = two_modes_k();
  test::MatrixSystem sys(Matrix::Identity(2, 2), Matrix::Zero(2, 2), k);
  StepControl control;
  control.time_step = 0.01;
  GeneralizedAlphaIntegrator integrator(sys, TimeScheme::newmark_average_acceleration(), control);
  IntegratorState s = integrator.initial_state(0.0, Eigen::Vector2d(1.0, 1e-3), Vector::Zero(2));
  const double e1 = mode_energy(s, 0, k), e2 = mode_energy(s, 1, k);
  integrator.integrate(s, 20.0, [&](const IntegratorState& st) {
    EXPECT_NEAR(mode_energy(st, 0, k), e1, 1e-12 * e1);
    EXPECT_NEAR(mode_energy(st, 1, k), e2, 1e-12 * e2);
    return true;
  });
}

TEST(HhtAndGeneralizedAlpha, DissipateOnlyTheHighFrequencies) {
  // At ω₂ h = 10 the spectral radius is near ρ∞ (0.82 for HHT α = −0.1, 0.8 for generalized-α):
  // after 2000 steps the stiff mode's energy is gone (< 1e-12 of its start), while the ω₁ h = 0.01
  // mode loses less than 1e-4 (numerical damping ∝ (ωh)³ there).
  const Matrix k = two_modes_k();
  for (const TimeScheme& scheme : {TimeScheme::hht(-0.1), TimeScheme::generalized_alpha(0.8)}) {
    test::MatrixSystem sys(Matrix::Identity(2, 2), Matrix::Zero(2, 2), k);
    StepControl control;
    control.time_step = 0.01;
    GeneralizedAlphaIntegrator integrator(sys, scheme, control);
    IntegratorState s = integrator.initial_state(0.0, Eigen::Vector2d(1.0, 1e-3), Vector::Zero(2));
    const double e1 = mode_energy(s, 0, k), e2 = mode_energy(s, 1, k);
    integrator.integrate(s, 20.0, [](const IntegratorState&) { return true; });
    EXPECT_LT(mode_energy(s, 1, k), 1e-12 * e2) << scheme.name;
    EXPECT_GT(mode_energy(s, 0, k), (1 - 1e-4) * e1) << scheme.name;
  }
}

TEST(AdaptiveStepping, ErrorAndStepCountScaleWithTheTolerance) {
  // The local error estimate h²|β − 1/6||Δa| is O(h³), so under control the step scales like
  // tol^(1/3) and the global error like tol^(2/3): per decade of tolerance 2.15× more steps and
  // 4.6× less error (asked: within 20 % and 30 %). The adaptive run must also be about as accurate
  // as a fixed step with the same number of steps (within 2.5×: measured 1.6–1.8× on this smooth
  // problem, the price of the rejected steps and of steps sized on a local estimate).
  const ForcedOscillator osc;
  const test::MatrixSystem sys = osc.system();
  auto run = [&](double tol, bool adaptive, double h, long* steps) {
    StepControl control;
    control.time_step = h;
    control.adaptive = adaptive;
    control.relative_tolerance = tol;
    GeneralizedAlphaIntegrator integrator(sys, TimeScheme::newmark_average_acceleration(), control);
    IntegratorState s = integrator.initial_state(0.0, Vector::Zero(1), Vector::Zero(1));
    const IntegrationReport rep =
        integrator.integrate(s, 2.0, [](const IntegratorState&) { return true; });
    EXPECT_EQ(rep.status, IntegrationReport::Status::Completed);
    if (steps) *steps = rep.stats.steps;
    return std::abs(s.q[0] - osc.exact(2.0));
  };
  long n4 = 0, n6 = 0;
  const double e4 = run(1e-4, true, 1e-3, &n4), e6 = run(1e-6, true, 1e-3, &n6);
  EXPECT_NEAR(std::pow(e4 / e6, 0.5), std::pow(10.0, 2.0 / 3.0), 0.3 * std::pow(10.0, 2.0 / 3.0));
  EXPECT_NEAR(std::pow(static_cast<double>(n6) / n4, 0.5), std::pow(10.0, 1.0 / 3.0),
              0.2 * std::pow(10.0, 1.0 / 3.0));
  const double fixed = run(0, false, 2.0 / n6, nullptr);
  EXPECT_LT(e6, 2.5 * fixed);
}

TEST(Integrator, ObserverCanStopTheRunAndKeepsTheState) {
  const ForcedOscillator osc;
  const test::MatrixSystem sys = osc.system();
  StepControl control;
  control.time_step = 0.01;
  GeneralizedAlphaIntegrator integrator(sys, TimeScheme::newmark_average_acceleration(), control);
  IntegratorState s = integrator.initial_state(0.0, Vector::Zero(1), Vector::Zero(1));
  const IntegrationReport rep =
      integrator.integrate(s, 2.0, [](const IntegratorState& st) { return st.time < 0.5 - 1e-9; });
  EXPECT_EQ(rep.status, IntegrationReport::Status::Stopped);
  EXPECT_NEAR(s.time, 0.5, 1e-9);
  EXPECT_EQ(rep.stats.steps, 50);
}

// Two disks on a shaft, in x and y each, spinning down: M q̈ + (C₀ + Ω G) q̇ + (K + Ω̇ Kst) q = f
// with Ω = 600 − 500 t rad/s and an unbalance force turning with the rotor. The integrator keeps
// one factorisation across many speeds and corrects its solves by a series; Newmark's average
// acceleration solved with a new LU at every step is the reference. Both are the same
// arithmetic up to rounding: 1e-11 of the largest displacement over 2000 steps.
TEST(Integrator, ASpeedChangingAtEveryStepIsSolvedAsWithANewFactorisationPerStep) {
  const double ip = 0.08, h = 1e-4, duration = 0.2;
  const Matrix m = Eigen::Vector4d(2.0, 2.0, 1.5, 1.5).asDiagonal();
  Matrix k(4, 4), g = Matrix::Zero(4, 4), kst = Matrix::Zero(4, 4);
  k << 3e5, 0, -1e5, 0, 0, 3e5, 0, -1e5, -1e5, 0, 2e5, 0, 0, -1e5, 0, 2e5;
  const Matrix c0 = 1e-4 * k;
  for (int d = 0; d < 2; ++d) {  // G and Kst of each disk, skew in (x, y)
    g(2 * d, 2 * d + 1) = ip;
    g(2 * d + 1, 2 * d) = -ip;
    kst(2 * d, 2 * d + 1) = 0.5 * ip;
    kst(2 * d + 1, 2 * d) = -0.5 * ip;
  }
  const auto speed = [](double t) { return 600.0 - 500.0 * t; };
  const auto force = [&](double t, Vector& f) {
    const double phase = 600.0 * t - 250.0 * t * t, w = speed(t);
    f[0] = 1e-3 * w * w * std::cos(phase);
    f[1] = 1e-3 * w * w * std::sin(phase);
  };
  test::MatrixSystem sys(m, c0, k, force);
  sys.vary(g, speed, kst, [](double) { return -500.0; });

  // The reference: a1 from (M + γh C₁ + βh² K₁) a₁ = f₁ − C₁ ṽ − K₁ q̃ at every step.
  const double beta = 0.25, gamma = 0.5;
  Vector q = Vector::Zero(4), v = Vector::Zero(4), f = Vector::Zero(4);
  force(0.0, f);
  Vector a = m.inverse() * f;
  const long steps = std::lround(duration / h);
  for (long i = 1; i <= steps; ++i) {
    const double t = static_cast<double>(i) * h;
    const Matrix c = c0 + speed(t) * g, kt = k - 500.0 * kst;
    const Vector qp = q + h * v + (0.5 - beta) * h * h * a, vp = v + (1 - gamma) * h * a;
    force(t, f);
    a = Eigen::PartialPivLU<Matrix>(m + gamma * h * c + beta * h * h * kt)
            .solve(f - c * vp - kt * qp);
    q = qp + beta * h * h * a;
    v = vp + gamma * h * a;
  }

  for (Index dense_limit : {Index{60}, Index{0}}) {  // dense inverse, sparse LU
    StepControl control;
    control.time_step = h;
    control.dense_limit = dense_limit;
    GeneralizedAlphaIntegrator integrator(sys, TimeScheme::newmark_average_acceleration(), control);
    IntegratorState s = integrator.initial_state(0.0, Vector::Zero(4), Vector::Zero(4));
    double peak = 0;
    const IntegrationReport rep = integrator.integrate(s, duration, [&](const IntegratorState& st) {
      peak = std::max(peak, st.q.cwiseAbs().maxCoeff());
      return true;
    });
    ASSERT_EQ(rep.status, IntegrationReport::Status::Completed);
    EXPECT_EQ(rep.stats.steps, steps);
    EXPECT_LT((s.q - q).cwiseAbs().maxCoeff(), 1e-11 * peak) << "dense_limit " << dense_limit;
    EXPECT_LT((s.v - v).cwiseAbs().maxCoeff(), 1e-11 * peak / h) << "dense_limit " << dense_limit;
    // The point of the series: far fewer factorisations than steps.
    EXPECT_LT(rep.stats.factorizations, steps / 10) << "dense_limit " << dense_limit;
  }
}

}  // namespace
}  // namespace rubdyn
