// Contact laws in time (interaction/contact_law.hpp): a point mass m flying at v₀ into a radial
// gap, against closed forms of the impact.
// - Elastic law N = k δᵉ: energy gives the deepest penetration δ_max = ((e+1) m v₀² /
// (2k))^(1/(e+1))
//   and the contact lasts T = 2 (δ_max/v₀) ∫₀¹ dx/√(1 − x^(e+1)) = 2 (δ_max/v₀) B(1/(e+1), ½)/(e+1)
//   (Hertz's impact for e = 3/2; Johnson, Contact Mechanics, §11.4).
// - Kelvin–Voigt N = k δ + c δ̇, floored at 0: the mass leaves the law when k δ + c δ̇ = 0, at
//   ω_d t* = π − atan(2ζ√(1−ζ²)/(1−2ζ²)), with the speed e v₀,
//   e = exp(−ζω_n t*) (−cos ω_d t* + ζ/√(1−ζ²) sin ω_d t*) (the damped oscillator's solution
//   δ = v₀/ω_d exp(−ζω_n t) sin ω_d t up to t*; after it the law would pull, so it exerts none).
#include <gtest/gtest.h>

#include <cmath>
#include <numbers>

#include "rubdyn/interaction/casing_profile.hpp"
#include "rubdyn/interaction/radial_gap.hpp"
#include "rubdyn/solvers/generalized_alpha.hpp"
#include "support/test_systems.hpp"

namespace rubdyn {
namespace {

struct Impact {
  double deepest = 0;              // largest penetration (in)
  double onset = NAN, exit = NAN;  // times δ crosses 0, interpolated (s)
  double exit_speed = 0;           // radial speed after the contact (in/s)
  double dissipated = 0;           // ∫ the element's dissipated power dt
};

// The mass starts at the centre with speed v₀ along x; the gap closes at x = clearance.
Impact fly_into(const RadialGapParameters& p, double m, double v0, double h, double duration) {
  const RadialGap gap("gap", 0, std::nullopt, p);
  const test::ElementOnPointMass sys(m, gap);
  StepControl control;
  control.time_step = h;
  control.newton_tolerance = 1e-12;
  GeneralizedAlphaIntegrator integrator(sys, TimeScheme::newmark_average_acceleration(), control);
  IntegratorState s = integrator.initial_state(0.0, Vector::Zero(2), Eigen::Vector2d(v0, 0));
  Impact out;
  double last_delta = -p.clearance, last_t = 0, last_power = 0;
  integrator.integrate(s, duration, [&](const IntegratorState& x) {
    const double delta = x.q.norm() - p.clearance;
    out.deepest = std::max(out.deepest, delta);
    const double power = sys.evaluate(x.time, x.q, x.v).dissipated_power;
    out.dissipated += 0.5 * (power + last_power) * (x.time - last_t);
    if (last_delta <= 0 && delta > 0)
      out.onset = last_t + (x.time - last_t) * (-last_delta) / (delta - last_delta);
    if (last_delta > 0 && delta <= 0) {
      out.exit = last_t + (x.time - last_t) * last_delta / (last_delta - delta);
      out.exit_speed = x.v[0];
    }
    last_delta = delta;
    last_t = x.time;
    last_power = power;
    return true;
  });
  return out;
}

TEST(ContactImpact, ElasticPowerLawsGiveTheirPenetrationAndDuration) {
  // m = 1 lbf·s²/in at 10 in/s, k = 1e6: contacts of 2–6 ms. h = T/4000: the average
  // acceleration rule's period error (ωh)²/12 with ω = π/T is 5e-8 (measured 6–8e-8 on the
  // penetration and the duration; the onset, where N is continuous, adds nothing visible).
  // Tolerance 1e-6.
  const double m = 1.0, v0 = 10.0;
  for (double e : {1.0, 1.5, 2.0}) {
    RadialGapParameters p;
    p.clearance = 0.05;
    p.stiffness = 1e6;
    p.exponent = e;
    const double deepest = std::pow((e + 1) * m * v0 * v0 / (2 * p.stiffness), 1 / (e + 1));
    const double duration = 2 * deepest / v0 * std::beta(1 / (e + 1), 0.5) / (e + 1);
    const Impact r = fly_into(p, m, v0, duration / 4000, p.clearance / v0 + 1.5 * duration);
    EXPECT_NEAR(r.deepest / deepest, 1.0, 1e-6) << "e = " << e;
    EXPECT_NEAR((r.exit - r.onset) / duration, 1.0, 1e-6) << "e = " << e;
    EXPECT_NEAR(r.exit_speed / -v0, 1.0, 1e-6) << "e = " << e;  // elastic: it comes back whole
    EXPECT_EQ(r.dissipated, 0.0);
  }
}

TEST(ContactImpact, KelvinVoigtDampingRestitutesAsTheDampedOscillatorLeavingAtZeroForce) {
  // ζ = 0.1 and 0.3 on k = 1e6 lbf/in, m = 1: ω_n = 1000 rad/s, h = 2e-7 s, so (ω_n h)²/12 =
  // 3e-9; the law's jump to c v₀ at the onset could cost up to 2ζω_n h = 1.2e-4 of the impulse,
  // but measured the whole error is 1–3e-9 on e and 3–5e-9 on the work. Tolerance 1e-7 on e.
  // The dissipated work (trapezoids of the element's power: c δ̇², then the
  // elastic energy ½ k δ*² the law drops when it lets go) must be the kinetic energy lost,
  // ½ m v₀² (1 − e²), to 1e-7.
  const double m = 1.0, k = 1e6, v0 = 10.0, wn = std::sqrt(k / m);
  for (double zeta : {0.1, 0.3}) {
    RadialGapParameters p;
    p.clearance = 0.05;
    p.stiffness = k;
    p.contact_damping = 2 * zeta * std::sqrt(k * m);
    const double s = std::sqrt(1 - zeta * zeta), wd = wn * s;
    const double leave = (std::numbers::pi - std::atan(2 * zeta * s / (1 - 2 * zeta * zeta))) / wd;
    const double e =
        std::exp(-zeta * wn * leave) * (-std::cos(wd * leave) + zeta / s * std::sin(wd * leave));
    const Impact r = fly_into(p, m, v0, 2e-7, p.clearance / v0 + 2 * std::numbers::pi / wd);
    EXPECT_NEAR(r.exit_speed / (-e * v0), 1.0, 1e-7) << "zeta = " << zeta << ", e = " << e;
    EXPECT_NEAR(r.dissipated / (0.5 * m * v0 * v0 * (1 - e * e)), 1.0, 1e-7) << "zeta = " << zeta;
    EXPECT_LT(e, 1.0);
  }
}

// A point mass bouncing inside an out-of-round casing without friction or damping: the force is
// the gradient of the contact's potential ½ k δ², δ = r − g − Δ(θ), so the energy
// ½ m |v|² + ½ k δ₊² is conserved (to the scheme's error), while the angular momentum about the
// centre changes at every bounce off the leaning wall; a round casing keeps both (a central
// force). Newmark's average acceleration rule conserves a linear system's energy and a central
// force's angular momentum only to O(h²) through the contact's onset and release: with 2000
// steps a contact, over some 20 bounces, the energy drifts by 1.0e-5 (out of round) and 5.5e-6
// (round), the round casing's angular momentum by 1e-7, while the out-of-round wall changes it by
// 2.6 times itself. Tolerances 1e-4, 1e-5 and 0.1.
TEST(ContactImpact, AnOutOfRoundCasingKeepsTheEnergyAndTurnsTheOrbit) {
  using std::numbers::pi;
  const double m = 1.0, k = 1e6;
  const auto bounce_around = [&](const CasingProfile& profile) {
    RadialGapParameters p;
    p.clearance = 0.05;
    p.stiffness = k;
    p.profile = profile;
    const RadialGap gap("gap", 0, std::nullopt, p);
    const test::ElementOnPointMass sys(m, gap);
    StepControl control;
    control.time_step = std::numbers::pi * std::sqrt(m / k) / 2000;  // contact time / 2000
    control.newton_tolerance = 1e-13;
    GeneralizedAlphaIntegrator integrator(sys, TimeScheme::newmark_average_acceleration(), control);
    IntegratorState s =
        integrator.initial_state(0.0, Eigen::Vector2d(0.0, 0.02), Eigen::Vector2d(10.0, 3.0));
    const auto energy = [&](const IntegratorState& x) {
      const double theta = std::atan2(x.q[1], x.q[0]);
      const double delta = x.q.norm() - p.clearance - profile.at(theta).change;
      return 0.5 * m * x.v.squaredNorm() + (delta > 0 ? 0.5 * k * delta * delta : 0.0);
    };
    const auto momentum = [&](const IntegratorState& x) {
      return m * (x.q[0] * x.v[1] - x.q[1] * x.v[0]);
    };
    const double e0 = energy(s), l0 = momentum(s);
    double drift = 0, turned = 0;
    integrator.integrate(s, 0.2, [&](const IntegratorState& x) {
      drift = std::max(drift, std::abs(energy(x) / e0 - 1));
      turned = std::max(turned, std::abs(momentum(x) - l0) / std::abs(l0));
      return true;
    });
    return std::pair{drift, turned};
  };
  const auto [drift, turned] =
      bounce_around(CasingProfile({0.0, pi / 2, pi, 3 * pi / 2}, {0.0, 0.01, -0.005, 0.01}));
  EXPECT_LT(drift, 1e-4);
  EXPECT_GT(turned, 0.1);  // the leaning wall turns the orbit
  const auto [round_drift, round_turned] = bounce_around(CasingProfile());
  EXPECT_LT(round_drift, 1e-4);
  EXPECT_LT(round_turned, 1e-5);  // a central force keeps m (x v_y − y v_x)
}

}  // namespace
}  // namespace rubdyn
