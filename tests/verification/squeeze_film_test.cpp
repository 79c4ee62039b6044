// A squeeze-film damper in time (interaction/squeeze_film_damper.hpp): a rigid rotor of mass m on
// a centring spring k inside a cavitated (π film) damper, driven by an unbalance U at ω. Its
// steady whirl is a circular centred orbit of radius r, where the damper's closed-form forces
// (Vance, Rotordynamics of Turbomachinery, §5; s = μ R L³ ω / c², ε = r / c)
//   F_r = −s 2ε²/(1−ε²)²,   F_t = −s π ε / (2 (1−ε²)^(3/2))
// balance the spring, the inertia and the unbalance:
//   ((k − m ω²) r − F_r)² + F_t² = (U ω²)²,
// whose left side grows with r, so the orbit is unique; it is solved here by bisection.
#include <gtest/gtest.h>

#include <cmath>
#include <numbers>

#include "rubdyn/interaction/squeeze_film_damper.hpp"
#include "rubdyn/solvers/generalized_alpha.hpp"
#include "support/test_systems.hpp"

namespace rubdyn {
namespace {

TEST(SqueezeFilmTransient, AnUnbalancedRotorSettlesOnTheCircularOrbitTheFilmForcesBalance) {
  // in-lbf-s: 38.6 lb on 1e4 lbf/in (ω_n = 316 rad/s), run at 200 rad/s; the damper (R = 2.5 in,
  // L = 0.8 in, c = 10 mil, 2.5 µreyn) damps it at about ζ = 0.16, so 0.6 s is 30 decay times.
  SqueezeFilmDamperParameters p{2.5, 0.8, 0.01, 2.5e-6};
  const double m = 0.1, k = 1e4, w = 200.0, U = 8e-4;
  const double s = p.viscosity * p.radius * std::pow(p.length, 3) * w / (p.clearance * p.clearance);
  const auto imbalance = [&](double r) {
    const double eps = r / p.clearance, root = 1 - eps * eps;
    const double fr = -s * 2 * eps * eps / (root * root);
    const double ft = -s * std::numbers::pi * eps / (2 * std::pow(root, 1.5));
    return std::hypot((k - m * w * w) * r - fr, ft) - U * w * w;
  };
  double lo = 0, hi = 0.999 * p.clearance;
  for (int i = 0; i < 200; ++i) (imbalance(0.5 * (lo + hi)) > 0 ? hi : lo) = 0.5 * (lo + hi);
  const double radius = 0.5 * (lo + hi);
  ASSERT_GT(radius / p.clearance, 0.3);  // a real film nonlinearity: ε well away from 0
  ASSERT_LT(radius / p.clearance, 0.9);

  const SqueezeFilmDamper sfd("sfd", 0, p);
  const test::ElementOnPointMass sys(m, sfd, k, [&](double t, Vector& f) {
    f[0] = U * w * w * std::cos(w * t);
    f[1] = U * w * w * std::sin(w * t);
  });
  StepControl control;
  const double period = 2 * std::numbers::pi / w;
  control.time_step = period / 400;
  control.newton_tolerance = 1e-12;
  GeneralizedAlphaIntegrator integrator(sys, TimeScheme::newmark_average_acceleration(), control);
  IntegratorState state = integrator.initial_state(0.0, Vector::Zero(2), Vector::Zero(2));
  const double end = 0.6;
  double smallest = 1e300, largest = 0;
  const IntegrationReport report = integrator.integrate(state, end, [&](const IntegratorState& x) {
    if (x.time > end - period) {  // the last turn
      smallest = std::min(smallest, x.q.norm());
      largest = std::max(largest, x.q.norm());
    }
    return true;
  });
  ASSERT_EQ(report.status, IntegrationReport::Status::Completed) << report.message;
  // Circular (the start-up has died out) and of the balanced radius. Newmark's error at 400
  // steps a turn is of order (ωh)²/12 = 2e-5 (measured 1.5e-5); tolerance 1e-4.
  EXPECT_NEAR(smallest / radius, 1.0, 1e-4);
  EXPECT_NEAR(largest / radius, 1.0, 1e-4);
}

}  // namespace
}  // namespace rubdyn
