// Flexible blades in a transient (theory.md §6.11): a deflected tip vibrates in the rotating
// frame at the frequency its spring, the spin's softening and the Coriolis coupling give (the
// Southwell formula when the blade is stiff along its span); the rigid-blade limit reproduces
// the rigid bladed disk's rub as 1/ω₀²; and the energy budget closes with the blades' motion.
#include <gtest/gtest.h>

#include <cmath>
#include <numbers>

#include "rubdyn/analysis/linear_system.hpp"
#include "rubdyn/analysis/rotor_transient_system.hpp"
#include "rubdyn/analysis/transient_analysis.hpp"
#include "rubdyn/interaction/bladed_disk.hpp"
#include "rubdyn/solvers/generalized_alpha.hpp"
#include "support/test_models.hpp"

namespace rubdyn {
namespace {

constexpr double kPi = std::numbers::pi;
constexpr double kMass = 10.0;  // kg, test::sprung_disk's

// Blades of 50 g modal mass at R_b = 0.5 m, 200 Hz at rest, S = 1.5, far from the casing.
BladedDiskParameters far_blades(double radial_stiffness) {
  BladedDiskParameters p;
  p.blades = 4;
  p.tip_radius = 0.5;
  p.casing_radius = 0.6;
  p.stiffness = 1e6;
  p.flexible = FlexibleBlade{0.05, 2 * kPi * 200, 1.5, radial_stiffness, 0};
  return p;
}

// The frequency (rad/s) of blade 0's tangential deflection η = d·e_β in the rotating frame,
// deflected by 1 mm along e_β at t = 0 and let go at Ω = 600 rad/s: from its zero crossings
// over 0.1 s (about 23 periods) at h = 2 µs.
double measured_blade_frequency(double radial_stiffness) {
  const double speed = 600;
  const auto disk = std::make_shared<BladedDisk>("fan", 0, far_blades(radial_stiffness));
  const RotorTransientSystem system(build_linear_system(test::sprung_disk(1e12, 1e12)),
                                    SpeedProfile::constant(speed), LoadSet{}, {disk});
  const Index own = system.own_dof_position(0);
  EXPECT_EQ(own, system.size() - 8);
  StepControl control;
  control.time_step = 2e-6;
  control.newton_tolerance = 1e-12;
  GeneralizedAlphaIntegrator integrator(system, TimeScheme::newmark_average_acceleration(),
                                        control);
  Vector q0 = Vector::Zero(system.size());
  q0[own + 1] = 1e-3;  // blade 0 at β = 0: e_β = (0, 1)
  Vector v0 = Vector::Zero(system.size());
  v0[own] = -speed * 1e-3;  // at rest in the rotating frame: ḋ = Ω × d
  IntegratorState s = integrator.initial_state(0.0, q0, v0);
  std::vector<double> crossings;
  double last_t = 0, last_eta = 1e-3;
  integrator.integrate(s, 0.1, [&](const IntegratorState& state) {
    const double beta = speed * state.time;
    const double eta = -std::sin(beta) * state.q[own] + std::cos(beta) * state.q[own + 1];  // d·e_β
    if ((eta > 0) != (last_eta > 0))
      crossings.push_back(last_t + (state.time - last_t) * last_eta / (last_eta - eta));
    last_t = state.time;
    last_eta = eta;
    return true;
  });
  EXPECT_GT(crossings.size(), 40u);
  return kPi * static_cast<double>(crossings.size() - 1) / (crossings.back() - crossings.front());
}

TEST(FlexibleBlades, ATipVibratesAtItsRotatingFrequencyAndSouthwellsWhenStiffAlongItsSpan) {
  // In the rotating frame the tip's (ξ along the span, η along the motion) obey
  //   m (ξ̈ − 2Ω η̇ − Ω² ξ) + k_r ξ = 0,   m (η̈ + 2Ω ξ̇ − Ω² η) + k_t η = 0,
  // with k_t = m (ω₀² + (S + 1) Ω²): ω⁴ − (a + b + 4Ω²) ω² + a b = 0, a = k_r/m − Ω²,
  // b = ω₀² + S Ω², whose lower root tends to Southwell's √b as k_r grows. The disk on 1e12 N/m
  // hardly moves (its part is 1e-10); Newmark's period error (ωh)²/12 is 7e-7.
  const double speed = 600, m = 0.05, w0 = 2 * kPi * 200, southwell = 1.5;
  const double b = w0 * w0 + southwell * speed * speed;
  for (double kr : {m * std::pow(10 * w0, 2), m * std::pow(100 * w0, 2)}) {
    const double a = kr / m - speed * speed, sum = a + b + 4 * speed * speed;
    const double coupled = std::sqrt(0.5 * (sum - std::sqrt(sum * sum - 4 * a * b)));
    const double measured = measured_blade_frequency(kr);
    EXPECT_NEAR(measured / coupled, 1.0, 1e-5) << kr;
    // The Coriolis coupling lowers it by about 2Ω²/a: 0.7 % and 7e-5 here.
    EXPECT_NEAR(measured / std::sqrt(b), 1.0, 3 * speed * speed / a) << kr;
  }
}

// 16 blades at R_b = 0.3 m, a casing `clearance` (m) away, 1e6 N/m per blade and friction 0.1.
BladedDiskParameters rubbing_blades(double clearance, std::optional<FlexibleBlade> flexible) {
  BladedDiskParameters p;
  p.blades = 16;
  p.tip_radius = 0.3;
  p.casing_radius = 0.3 + clearance;
  p.stiffness = 1e6;
  p.friction = PiecewiseLinear(0.1);
  p.flexible = flexible;
  return p;
}

// A 16-blade disk whirling on the unbalance's orbit of about 1 mm at 300 rad/s inside a 0.5 mm
// clearance with friction 0.1, 4 turns: rigid blades, or flexible ones of 20 g at `hz`, stiff
// along the span in proportion (1e9 N/m at 300 Hz).
TransientResult whirl_rub(std::optional<double> hz, double rho_infinity = 1.0) {
  const RotorModel model = test::sprung_disk(1e6, 1e6, 50.0);
  LoadSet loads;
  const double speed = 300;
  loads.unbalances.push_back({0, 1e-3 * (1e6 - kMass * speed * speed) / (speed * speed), 0, 0});
  std::optional<FlexibleBlade> flexible;
  if (hz) flexible = FlexibleBlade{0.02, 2 * kPi * *hz, 1.2, 1e9 * std::pow(*hz / 300, 2), 0.02};
  const BladedDiskParameters p = rubbing_blades(5e-4, flexible);
  const RotorTransientSystem system(build_linear_system(model), SpeedProfile::constant(speed),
                                    loads, {std::make_shared<BladedDisk>("fan", 0, p)});
  TransientSettings settings;
  settings.duration = 4 * 2 * kPi / speed;
  settings.control.time_step = 2 * kPi / speed / 400;
  if (rho_infinity < 1) settings.scheme = TimeScheme::generalized_alpha(rho_infinity);
  settings.probe_nodes = {0};
  return run_transient(model, system, settings);
}

// The largest |Δu| of the disk between two runs, over the rigid one's largest |u| (ux, uy).
double orbit_difference(const TransientResult& r, const TransientResult& rigid) {
  const Matrix& a = r.probe_displacement[0];
  const Matrix& b = rigid.probe_displacement[0];
  return (a.leftCols<2>() - b.leftCols<2>()).cwiseAbs().maxCoeff() /
         b.leftCols<2>().cwiseAbs().maxCoeff();
}

TEST(FlexibleBlades, StifferBladesTendToTheRigidBladedDisk) {
  // The tips' compliance (1/(m ω₀²) along the motion, 1/k_r along the span) beside the
  // contact's: the disk's orbit differs from the rigid blades' by a part falling as 1/ω₀².
  const TransientResult rigid = whirl_rub(std::nullopt);
  ASSERT_EQ(rigid.status, TransientResult::Status::Completed) << rigid.message;
  ASSERT_GT(*std::max_element(rigid.interactions[0].contacts.begin(),
                              rigid.interactions[0].contacts.end()),
            0);
  std::vector<double> differences;
  for (double hz : {300.0, 300.0 * std::sqrt(10.0), 3000.0}) {
    const TransientResult r = whirl_rub(hz);
    ASSERT_EQ(r.status, TransientResult::Status::Completed) << r.message;
    ASSERT_EQ(r.time.size(), rigid.time.size());
    differences.push_back(orbit_difference(r, rigid));
  }
  // Each tenfold ω₀² (and k_r): a tenth of the difference. Measured 9.9e-3, 1.02e-3 and
  // 1.03e-4 of the orbit at 300, 949 and 3000 Hz. Required: below a fifth at each step, and
  // 2e-4 at 3 kHz.
  EXPECT_LT(differences[1], differences[0] / 5);
  EXPECT_LT(differences[2], differences[1] / 5);
  EXPECT_LT(differences[2], 2e-4);
}

TEST(FlexibleBlades, AVerySpanStiffBladeNeedsNumericalDampingAndIsWarnedOf) {
  // 30 kHz blades with k_r = 1e13 N/m: √(k_r/m) h = 1165. Under average acceleration the
  // rotating span spring grew by the end of the 4 turns (a difference of the order of the orbit,
  // measured); generalized-α with ρ∞ = 0.9 damps it, and the run tends to the rigid blades'
  // (measured 5e-6 of the orbit). The undamped run is warned of, naming the remedy.
  const TransientResult rigid = whirl_rub(std::nullopt);
  const TransientResult undamped = whirl_rub(30000);
  ASSERT_EQ(undamped.warnings.size(), 1u);
  EXPECT_NE(undamped.warnings[0].find("generalized-alpha"), std::string::npos)
      << undamped.warnings[0];
  const TransientResult damped = whirl_rub(30000, 0.9);
  ASSERT_EQ(damped.status, TransientResult::Status::Completed) << damped.message;
  EXPECT_TRUE(damped.warnings.empty());
  const TransientResult rigid_damped = whirl_rub(std::nullopt, 0.9);
  EXPECT_LT(orbit_difference(damped, rigid_damped), 1e-4);
  EXPECT_GT(orbit_difference(undamped, rigid), 0.1);
}

TEST(FlexibleBlades, TheEnergyBudgetClosesWithTheBladesMotionInIt) {
  // A free spin: the disk free in torsion, 16 flexible blades (500 Hz, 2 % damping) rubbing with
  // friction 0.1 for 0.1 s at h = 20 µs. The blades' kinetic energy is in ½ vᵀ M v (their
  // modal masses coupled to the disk) and their springs' and damping's work in the
  // interaction's: average acceleration closes the budget to the Newton tolerance (1e-9 of the
  // spin energy required).
  const RotorModel model = test::sprung_disk(1e6, 0.0, 50.0);
  LoadSet loads;
  loads.unbalances.push_back({0, 1e-3, 0, 0});
  const BladedDiskParameters p =
      rubbing_blades(3e-4, FlexibleBlade{0.02, 2 * kPi * 500, 1.2, 1e9, 0.02});
  const RotorTransientSystem system(build_linear_system(model), SpeedProfile::constant(0.0), loads,
                                    {std::make_shared<BladedDisk>("fan", 0, p)}, {},
                                    FreeSpin{300.0, {}, std::nullopt});
  TransientSettings settings;
  settings.duration = 0.1;
  settings.control.time_step = 2e-5;
  settings.probe_nodes = {0};
  const TransientResult r = run_transient(model, system, settings);
  ASSERT_EQ(r.status, TransientResult::Status::Completed) << r.message;
  ASSERT_GT(*std::max_element(r.interactions[0].contacts.begin(), r.interactions[0].contacts.end()),
            0);
  double worst = 0;
  for (const EnergyBudgetRow& row : r.spin->energy) worst = std::max(worst, std::abs(row.residual));
  EXPECT_LT(worst, 1e-9 * r.spin->energy.front().spin_kinetic);
  EXPECT_LT(r.spin->energy.back().interactions,
            0.0);  // the rub and the blades' damping took energy
}

}  // namespace
}  // namespace rubdyn
