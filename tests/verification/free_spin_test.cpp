// A free spool (theory.md §2.10): the speed follows from the torques on the rotor. Checked
// against the closed forms of a spool under a constant torque, a linear drag and a windmilling
// torque; the spin's kinetic energy against the torques' work; and the rigid-body share of a rub
// torque, which goes to the spin and not into a drift of the twist.
#include <gtest/gtest.h>

#include <cmath>

#include "rubdyn/analysis/transient_analysis.hpp"
#include "rubdyn/core/error.hpp"
#include "rubdyn/elements/material.hpp"
#include "rubdyn/elements/rigid_disk.hpp"
#include "rubdyn/elements/spring_damper.hpp"
#include "rubdyn/elements/timoshenko_shaft.hpp"
#include "rubdyn/interaction/radial_gap.hpp"

namespace rubdyn {
namespace {

constexpr double kMass = 10.0, kPolar = 0.02, kDiametral = 0.01;  // kg, kg·m²
constexpr double kStiffness = 1e6;                                // N/m, N·m/rad

// A disk on springs in every direction but torsion, which is free: the spool is the disk.
RotorModel disk_free_in_torsion(double torsion_stiffness = 0.0) {
  SupportCoefficients s;
  for (int d = 0; d < 5; ++d) s.stiffness(d, d) = kStiffness;
  s.stiffness(5, 5) = torsion_stiffness;
  s.damping(0, 0) = s.damping(1, 1) = 200.0;
  return RotorModel("disk", UnitSystem::SI, {{1, 0.0}},
                    {std::make_shared<RigidDisk>(0, DiskProperties{kMass, kPolar, kDiametral}),
                     std::make_shared<SpringDamper>(0, s)},
                    NoDamping{});
}

// A side load keeps the lateral DOFs in the integration and exerts no torque.
LoadSet side_load() {
  LoadSet loads;
  loads.constant.push_back({global_dof(0, Dof::Ux), 100.0});
  return loads;
}

TransientResult run_free(const RotorModel& model, const LoadSet& loads, FreeSpin spin,
                         double duration, double h,
                         std::vector<std::shared_ptr<const ForceElement>> forces = {}) {
  const RotorTransientSystem system(build_linear_system(model), SpeedProfile::constant(0.0), loads,
                                    std::move(forces), {}, std::move(spin));
  TransientSettings settings;
  settings.duration = duration;
  settings.control.time_step = h;
  settings.probe_nodes = {0};
  return run_transient(model, system, settings);
}

TEST(FreeSpin, AConstantTorqueChangesTheSpeedLinearly) {
  // J Ω̇ = T: Ω(t) = Ω₀ + T t / J and ψ(t) = Ω₀ t + T t² / (2 J). The trapezoidal rule is exact
  // for a linear Ω, so both hold to round-off (1e-12 of Ω₀, of ψ at the end).
  FreeSpin spin{250.0, {}, std::nullopt};
  const double torque = -0.5;  // N·m
  spin.torques.versus_time = PiecewiseLinear(torque);
  const TransientResult r = run_free(disk_free_in_torsion(), side_load(), spin, 1.0, 1e-3);
  ASSERT_EQ(r.status, TransientResult::Status::Completed) << r.message;
  ASSERT_TRUE(r.spin);
  EXPECT_DOUBLE_EQ(r.spin->polar_inertia, kPolar);
  for (std::size_t i = 0; i < r.time.size(); ++i) {
    const double t = r.time[i];
    EXPECT_NEAR(r.speed[i], 250.0 + torque * t / kPolar, 1e-12 * 250.0);
    EXPECT_NEAR(r.angle[i], 250.0 * t + torque * t * t / (2 * kPolar), 1e-12 * 250.0);
    EXPECT_NEAR(r.spin->acceleration[i], torque / kPolar, 1e-12 * 25.0);
  }
  EXPECT_NEAR(r.speed.back(), 225.0, 1e-10);
}

// |Ω(h) − exact| at t = 0.5 s under a linear drag b Ω: Ω = Ω₀ exp(−b t / J).
double linear_drag_error(double h) {
  FreeSpin spin{250.0, {}, std::nullopt};
  spin.torques.drag_linear = 0.02;  // N·m·s/rad: a time constant J / b = 1 s
  const TransientResult r = run_free(disk_free_in_torsion(), side_load(), spin, 0.5, h);
  EXPECT_EQ(r.status, TransientResult::Status::Completed) << r.message;
  return std::abs(r.speed.back() - 250.0 * std::exp(-0.5));
}

TEST(FreeSpin, ALinearDragDecaysTheSpeedExponentiallyAtSecondOrder) {
  // The trapezoidal rule's global error is O(h²): halving h divides it by 4 (3.9 to 4.1 allowed
  // for the higher-order terms at these steps), and at h = 1e-3 s it is ≈ Ω₀ e^{-½} ½ h²/12
  // (b/J)³... below 1e-6 of Ω₀.
  const double coarse = linear_drag_error(2e-3), fine = linear_drag_error(1e-3);
  EXPECT_LT(fine, 1e-6 * 250.0);
  EXPECT_GT(coarse / fine, 3.9);
  EXPECT_LT(coarse / fine, 4.1);
}

TEST(FreeSpin, AWindmillingTorqueSettlesAtItsZero) {
  // T(Ω) = k (Ω* − Ω) as a table crossing zero at the windmilling speed Ω* = 100 rad/s, with
  // drag as well: the equilibrium is where T(Ω) + drag(Ω) = 0. With k = 0.01 N·m·s and
  // b = 0.01 N·m·s: k (100 − Ω) = b Ω, Ω_eq = 50 rad/s, approached as exp(−(k + b) t / J) with
  // J / (k + b) = 1 s. After 20 time constants it holds Ω_eq to 1e-7 (e^{-20} · 200 = 4e-7 rad/s
  // of transient left, plus the O(h²) error of a decaying exponential, 1e-7 at h = 1e-3 s).
  FreeSpin spin{250.0, {}, std::nullopt};
  spin.torques.versus_speed = PiecewiseLinear({0.0, 300.0}, {1.0, -2.0});  // 0.01 (100 − Ω)
  spin.torques.drag_linear = 0.01;
  const TransientResult r = run_free(disk_free_in_torsion(), side_load(), spin, 20.0, 1e-3);
  ASSERT_EQ(r.status, TransientResult::Status::Completed) << r.message;
  EXPECT_NEAR(r.speed.back(), 50.0, 1e-6 * 50.0);
  // Halfway, the closed form Ω_eq + (Ω₀ − Ω_eq) e^{−t}.
  const std::size_t mid = r.time.size() / 20;  // t ≈ 1 s
  EXPECT_NEAR(r.speed[mid], 50.0 + 200.0 * std::exp(-r.time[mid]), 1e-6 * 250.0);
  // The torques cancel at the end.
  EXPECT_NEAR(r.spin->torque.back().total(), 0.0, 1e-8);
}

// A disk rubbing a radial gap with friction at a contact radius, pushed out by an unbalance.
std::shared_ptr<const ForceElement> rubbing_gap(double radius) {
  RadialGapParameters p;
  p.clearance = 1e-4;
  p.stiffness = 5e6;
  p.friction = PiecewiseLinear(0.2);
  p.radius = radius;
  return std::make_shared<RadialGap>("gap", 0, std::nullopt, p);
}

TEST(FreeSpin, TheSpinEnergyChangeEqualsTheTorquesWork) {
  // ½ J (Ω² − Ω₀²) = Σ ∫ T Ω dt with the work summed as h/2 (T₀ + T₁)(Ω₀ + Ω₁)/2, which the
  // trapezoidal update makes an identity: it holds to round-off (1e-9 of ½ J Ω₀², the Newton
  // tolerance 1e-10 on the speed times 2 for the square, with margin) at every recorded time.
  // The rub torque decelerates: its work is negative and the largest share.
  LoadSet loads;
  loads.unbalances.push_back({0, 1e-3, 0.0, 0.0});
  FreeSpin spin{250.0, {}, std::nullopt};
  spin.torques.drag_quadratic = 1e-6;
  const TransientResult r =
      run_free(disk_free_in_torsion(), loads, spin, 0.2, 1e-5, {rubbing_gap(0.05)});
  ASSERT_EQ(r.status, TransientResult::Status::Completed) << r.message;
  const double e0 = r.spin->kinetic_energy.front();
  for (std::size_t i = 0; i < r.time.size(); ++i)
    EXPECT_NEAR(r.spin->kinetic_energy[i] - e0, r.spin->work[i].total(), 1e-9 * e0);
  EXPECT_LT(r.spin->work.back().interactions, 0.0);
  EXPECT_LT(r.speed.back(), 250.0);
  EXPECT_LT(std::abs(r.spin->work.back().drag), std::abs(r.spin->work.back().interactions));
  // On a one-disk spool the whole rub torque is rigid-body: the twist is not loaded. It moves
  // only within Newton's tolerance (measured 1.1e-12 rad), where a prescribed speed lets the
  // same torque spin the twist up by radians (the rigid-body motion the free spin takes).
  const auto twist = [](const TransientResult& run) {
    return run.probe_displacement[0].col(static_cast<Index>(Dof::Rz)).cwiseAbs().maxCoeff();
  };
  EXPECT_LT(twist(r), 1e-10);
  const RotorModel model = disk_free_in_torsion();
  const RotorTransientSystem prescribed(build_linear_system(model), SpeedProfile::constant(250.0),
                                        loads, {rubbing_gap(0.05)});
  TransientSettings settings;
  settings.duration = 0.2;
  settings.control.time_step = 1e-5;
  settings.probe_nodes = {0};
  const TransientResult held = run_transient(model, prescribed, settings);
  EXPECT_GT(twist(held), 1e-3);
}

// Two disks on an elastic shaft free in torsion, on bearings at both ends: the rub torque at one
// disk twists the shaft, and its rigid-body share slows the spin.
RotorModel two_disks_on_a_shaft() {
  const Material steel{"steel", 2.1e11, 8.1e10, 7800.0};
  const ShaftSection section{0.04, 0.0};
  std::vector<std::shared_ptr<const Element>> e;
  for (int i = 0; i < 4; ++i)
    e.push_back(std::make_shared<TimoshenkoShaft>(i, i + 1, 0.2, section, steel, 0.9));
  e.push_back(std::make_shared<RigidDisk>(1, DiskProperties{kMass, 0.05, 0.025}));
  e.push_back(std::make_shared<RigidDisk>(3, DiskProperties{kMass, 0.05, 0.025}));
  SupportCoefficients bearing;
  bearing.stiffness(0, 0) = bearing.stiffness(1, 1) = bearing.stiffness(2, 2) = 1e7;
  bearing.damping(0, 0) = bearing.damping(1, 1) = 500.0;
  e.push_back(std::make_shared<SpringDamper>(0, bearing));
  e.push_back(std::make_shared<SpringDamper>(4, bearing));
  return RotorModel("two disks", UnitSystem::SI, {{1, 0.0}, {2, 0.2}, {3, 0.4}, {4, 0.6}, {5, 0.8}},
                    e, NoDamping{});
}

TransientResult rub_on_two_disks(TimeScheme scheme) {
  const RotorModel model = two_disks_on_a_shaft();
  LoadSet loads;
  loads.unbalances.push_back({1, 2e-3, 0.0, 0.0});
  loads.gravity = Eigen::Vector3d(0.0, -9.81, 0.0);
  FreeSpin spin{300.0, {}, std::nullopt};
  spin.torques.drag_linear = 1e-3;
  spin.torques.versus_time = PiecewiseLinear({0.0, 0.05}, {0.0, 2.0});  // a drive from 0.05 s on
  RadialGapParameters p;
  p.clearance = 5e-5;
  p.stiffness = 2e7;
  p.friction = PiecewiseLinear(0.15);
  p.radius = 0.1;
  const RotorTransientSystem system(build_linear_system(model), SpeedProfile::constant(0.0), loads,
                                    {std::make_shared<RadialGap>("gap", 1, std::nullopt, p)}, {},
                                    spin);
  TransientSettings settings;
  settings.duration = 0.1;
  settings.control.time_step = 1e-5;
  settings.scheme = std::move(scheme);
  settings.probe_nodes = {1, 3};
  return run_transient(model, system, settings);
}

TEST(FreeSpin, TheWholeEnergyBudgetClosesToRoundOffAtAverageAcceleration) {
  // Vibration and spin energy against the work of the loads (unbalance, gravity), the rub's
  // forces and torques, the unbalance's reaction, drag and drive, the dampers, and the Ω G and
  // Ω̇ Kst terms, each summed as Δqᵀ (F₀ + F₁)/2: for Newmark's average acceleration an identity
  // of the scheme, up to round-off and the Newton tolerance: 1e-12 of the spin energy allowed
  // over 10⁴ steps (measured 1.0e-14: 4.7e-11 J of 4571 J). The rub takes energy out; the
  // gyroscopic work is round-off (G skew); a kink of the drive table (a breakpoint) is stepped over
  // without a jump in the residual.
  const TransientResult r = rub_on_two_disks(TimeScheme::newmark_average_acceleration());
  ASSERT_EQ(r.status, TransientResult::Status::Completed) << r.message;
  const auto& rows = r.spin->energy;
  const double scale = rows.front().spin_kinetic;
  double worst = 0;
  for (const EnergyBudgetRow& e : rows) worst = std::max(worst, std::abs(e.residual));
  EXPECT_LT(worst, 1e-12 * scale);
  const EnergyBudgetRow& end = rows.back();
  EXPECT_LT(end.interactions, 0.0);
  EXPECT_GT(end.damping, 0.0);
  EXPECT_GT(end.drive, 0.0);  // 2 N·m for 0.05 s outweighs the drag
  EXPECT_LT(std::abs(end.gyroscopic), 1e-9 * scale);
  EXPECT_GT(end.kinetic + end.strain, 0.0);
  ASSERT_GT(*std::max_element(r.interactions[0].contacts.begin(), r.interactions[0].contacts.end()),
            0);
}

TEST(FreeSpin, AlgorithmicDampingShowsAsTheBudgetsResidual) {
  // Generalized-α with ρ∞ = 0.6 dissipates the high frequencies: the same budget then leaves a
  // residual below zero, the energy the scheme took: measured −1.3e-6 J (−2.9e-10 of the spin
  // energy), 10⁴ times what average acceleration leaves; −1e-11 of it required.
  const TransientResult r = rub_on_two_disks(TimeScheme::generalized_alpha(0.6));
  ASSERT_EQ(r.status, TransientResult::Status::Completed) << r.message;
  const double scale = r.spin->energy.front().spin_kinetic;
  EXPECT_LT(r.spin->energy.back().residual, -1e-11 * scale);
}

TEST(FreeSpin, RayleighDampingIsAllowedButATorsionalDamperToGroundIsNot) {
  // α M damps the twist, whose rigid-body motion the spool keeps at 0; a damper on rz to ground
  // would damp the spin itself, which the model leaves to the drag: refused, naming it.
  const RotorModel shaft = two_disks_on_a_shaft();
  const RotorModel rayleigh(shaft.name(), shaft.units(), shaft.nodes(), shaft.elements(),
                            RayleighDamping{5.0, 1e-5});
  EXPECT_NO_THROW(spool_torsion_dofs(build_linear_system(rayleigh), 1, &rayleigh));
  SupportCoefficients torsional;
  torsional.damping(5, 5) = 10.0;
  std::vector<std::shared_ptr<const Element>> elements = shaft.elements();
  elements.push_back(std::make_shared<SpringDamper>(4, torsional));
  const RotorModel damped(shaft.name(), shaft.units(), shaft.nodes(), elements, NoDamping{});
  try {
    spool_torsion_dofs(build_linear_system(damped), 1, &damped);
    FAIL() << "a torsional damper to ground was accepted";
  } catch (const ModelError& e) {
    EXPECT_NE(std::string(e.what()).find("damping at node 5 rz"), std::string::npos) << e.what();
  }
}

TEST(FreeSpin, ASpoolHeldInTorsionIsRefused) {
  FreeSpin spin{250.0, {}, std::nullopt};
  try {
    run_free(disk_free_in_torsion(1e5), side_load(), spin, 0.01, 1e-3);
    FAIL() << "a spool held in torsion was accepted";
  } catch (const ModelError& e) {
    EXPECT_NE(std::string(e.what()).find("free in torsion"), std::string::npos) << e.what();
  }
}

}  // namespace
}  // namespace rubdyn
