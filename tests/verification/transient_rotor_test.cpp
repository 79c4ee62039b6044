// The transient engine on rotors: Jeffcott steady unbalance response against the closed form
// (tests/data/reference_cases/closed_form_jeffcott_unbalance.json); the reference rotor started on
// its harmonic steady state (rubdyn unbalance) must stay on it; and the Ω̇ terms of a spin-down
// (unbalance Ω̇ part and Kst) against an independent integration of the full rigid-body equations.
#include <gtest/gtest.h>

#include <Eigen/Dense>
#include <cmath>
#include <numbers>

#include "rubdyn/analysis/static_analysis.hpp"
#include "rubdyn/analysis/transient_analysis.hpp"
#include "rubdyn/analysis/unbalance_response.hpp"
#include "rubdyn/core/units.hpp"
#include "rubdyn/elements/rigid_disk.hpp"
#include "rubdyn/elements/spring_damper.hpp"
#include "rubdyn/io/model_reader.hpp"
#include "support/reference_case.hpp"
#include "support/test_models.hpp"

namespace rubdyn {
namespace {

using test::disk_on_springs;

// Least-squares fit x(t) ≈ a cos(Ωt) + b sin(Ωt) over the samples with t ≥ t_from.
std::pair<double, double> harmonic_fit(const std::vector<double>& t, const Matrix& x, int col,
                                       double speed, double t_from) {
  Eigen::Matrix2d n = Eigen::Matrix2d::Zero();
  Eigen::Vector2d r = Eigen::Vector2d::Zero();
  for (std::size_t k = 0; k < t.size(); ++k) {
    if (t[k] < t_from) continue;
    const Eigen::Vector2d phi(std::cos(speed * t[k]), std::sin(speed * t[k]));
    n += phi * phi.transpose();
    r += phi * x(static_cast<Index>(k), col);
  }
  const Eigen::Vector2d ab = n.ldlt().solve(r);
  return {ab[0], ab[1]};
}

TEST(TransientJeffcott, SteadyUnbalanceAmplitudeAndPhaseMatchTheClosedForm) {
  // After 1 s (16 decay time constants 1/ζωn: the start transient is down to 1e-7) the response
  // is fitted over the last 0.1 s. Average acceleration's period error (Ωh)²/12 ≤ 1.4e-5 at
  // h = 2e-5 is amplified at most 1/(2ζ) = 10 times at resonance: amplitude to 5e-4 relative,
  // phase to 0.05°.
  const auto ref = test::load_reference_case("closed_form_jeffcott_unbalance.json");
  const auto& m = ref["model"];
  const double mass = m["m_kg"], k = m["k_N_m"], c = m["c_Ns_m"], e = m["e_m"], wn = m["wn_rad_s"];
  const RotorModel model = disk_on_springs(mass, 0.02, 0.01, k, c, 1e5);
  const LinearRotorSystem linear = build_linear_system(model);
  for (std::size_t i = 0; i < ref["expected"]["r"].size(); ++i) {
    const double r = ref["expected"]["r"][i], speed = r * wn;
    LoadSet loads;
    loads.unbalances.push_back({0, mass * e, 0.0, 0.0});
    const RotorTransientSystem system(linear, SpeedProfile::constant(speed), loads, {});
    TransientSettings s;
    s.duration = 1.0;
    s.control.time_step = 2e-5;
    s.probe_nodes = {0};
    const TransientResult result = run_transient(model, system, s);
    ASSERT_EQ(result.status, TransientResult::Status::Completed);
    // f_x = UΩ² cos Ωt; the response x = A cos(Ωt − lag) = A cos(lag) cos Ωt + A sin(lag) sin Ωt.
    const auto [a, b] = harmonic_fit(result.time, result.probe_displacement[0], 0, speed, 0.9);
    const double amplitude = std::hypot(a, b), lag = std::atan2(b, a) * 180 / std::numbers::pi;
    const double want_a = ref["expected"]["A_m"][i], want_lag = ref["expected"]["phase_deg"][i];
    EXPECT_NEAR(amplitude, want_a, 5e-4 * want_a) << "r = " << r;
    EXPECT_NEAR(lag, want_lag, 0.05) << "r = " << r;
  }
}

TEST(TransientReferenceRotor, StaysOnTheHarmonicUnbalanceResponse) {
  // Started on q = Re(Q), q̇ = Re(iΩQ) of the frequency-domain solution (rubdyn unbalance), the
  // time integration must follow Re(Q e^{iΩt}) — at 2000, 4000 and 6000 rpm with 2 % modal
  // damping, for 0.05 s at h = 1e-5 s. Newmark's phase error (Ωh)²/12 ≤ 3.3e-6 per radian grows
  // to ≤ 1e-3 of the amplitude over 30 rad of rotation; tolerance 2e-3 of the orbit radius.
  const RotorModel undamped =
      read_model_file(std::string(RUBDYN_EXAMPLES_DIR) + "/reference_rotor/rotor.toml");
  const RotorModel model(undamped.name(), undamped.units(), undamped.nodes(), undamped.elements(),
                         ModalDamping{0.02});
  const LinearRotorSystem linear = build_linear_system(model);
  const Index disk = model.node_index(1);
  for (double rpm : {2000.0, 4000.0, 6000.0}) {
    const double speed = rpm_to_rad_s(rpm);
    LoadSet loads;
    loads.unbalances.push_back({disk, 0.2, 0.0, 0.0});
    const ComplexVector q = unbalance_response(linear, loads.unbalances, {speed}).amplitudes[0];
    TransientSettings s;
    s.duration = 0.05;
    s.control.time_step = 1e-5;
    s.initial = TransientSettings::Initial::Given;
    s.q0 = q.real();
    s.v0 = (Complex(0, speed) * q).real();
    s.probe_nodes = {disk};
    const RotorTransientSystem system(linear, SpeedProfile::constant(speed), loads, {});
    const TransientResult result = run_transient(model, system, s);
    ASSERT_EQ(result.status, TransientResult::Status::Completed);
    const double radius = std::abs(q[global_dof(disk, Dof::Ux)]);
    double worst = 0;
    for (std::size_t k = 0; k < result.time.size(); ++k) {
      const Complex rot = std::exp(Complex(0, speed * result.time[k]));
      const double ex = (q[global_dof(disk, Dof::Ux)] * rot).real();
      const double ey = (q[global_dof(disk, Dof::Uy)] * rot).real();
      const auto row = static_cast<Index>(k);
      worst = std::max(worst, std::hypot(result.probe_displacement[0](row, 0) - ex,
                                         result.probe_displacement[0](row, 1) - ey));
    }
    EXPECT_LT(worst, 2e-3 * radius) << rpm << " rpm, orbit radius " << radius;
    // A linear constant-speed run factorises its iteration matrix once (twice if the last step
    // is shortened to land on the end time).
    EXPECT_LE(result.stats.factorizations, 2);
    EXPECT_EQ(result.stats.newton_iterations, result.stats.steps);
  }
}

// Independent reference for a spin-down: the disk as a full rigid body (Tait–Bryan angles α about
// x, β about y, then the spin φ about the body axis, φ̇ prescribed) integrated by RK4 from
// dH/dt = M with H = I(n) ω, I = Id (1 − n nᵀ) + Ip n nᵀ, a drive torque about the fixed z axis
// holding φ̈ = Ω̇ (the equations of theory.md §2.2 assume this: a drive torque about the tilted
// disk axis n would have x, y components Ip Ω̇ (ry, −rx) that cancel the Ω̇ Kst term; see
// theory.md §2.3),
// and its centre under the unbalance point mass m_u at radius e (Lagrange:
// (m + m_u) ẍ + k x = m_u e (ψ̇² cos ψ + ψ̈ sin ψ), ψ integrated as a state).
struct RigidDiskReference {
  double m, mu, e, ip, id, k, kr;
  std::function<double(double)> speed, acceleration;
  // false: the drive torque acts along e_x × e2, the axis normal to the two tilt axes, so that it
  // works on φ alone: Lagrange's equations with φ prescribed and no force on the tilts, the
  // Lalanne–Ferraris form (theory.md §2.3).
  bool drive_about_fixed_axis = true;

  // State: x, y, ẋ, ẏ, α, β, α̇, β̇, ψ.
  using State = Eigen::Matrix<double, 9, 1>;
  State derivative(double t, const State& s) const {
    State d = State::Zero();
    const double w = speed(t), wd = acceleration(t), psi = s[8];
    const double fx = mu * e * (w * w * std::cos(psi) + wd * std::sin(psi));
    const double fy = mu * e * (w * w * std::sin(psi) - wd * std::cos(psi));
    d[0] = s[2];
    d[1] = s[3];
    d[2] = (fx - k * s[0]) / (m + mu);
    d[3] = (fy - k * s[1]) / (m + mu);
    const double a = s[4], b = s[5], ad = s[6], bd = s[7];
    const Eigen::Vector3d ex(1, 0, 0);
    const Eigen::Matrix3d rx = Eigen::AngleAxisd(a, ex).toRotationMatrix();
    const Eigen::Matrix3d ry = Eigen::AngleAxisd(b, Eigen::Vector3d::UnitY()).toRotationMatrix();
    const Eigen::Vector3d e2 = rx * Eigen::Vector3d::UnitY();
    const Eigen::Vector3d n = rx * ry * Eigen::Vector3d::UnitZ();
    const Eigen::Vector3d omega_tilt = ad * ex + bd * e2;
    const Eigen::Vector3d omega = omega_tilt + w * n;
    const Eigen::Vector3d ndot = omega_tilt.cross(n);
    const Eigen::Vector3d e2dot = (ad * ex).cross(e2);
    const Eigen::Matrix3d inertia =
        id * (Eigen::Matrix3d::Identity() - n * n.transpose()) + ip * n * n.transpose();
    const Eigen::Matrix3d inertia_dot = (ip - id) * (ndot * n.transpose() + n * ndot.transpose());
    // I (α̈ e_x + β̈ e2) − T e_z = M_spring − İ ω − I (β̇ ė2 + Ω̇ n + Ω ṅ)
    const Eigen::Vector3d spring(-kr * a, -kr * b, 0);
    const Eigen::Vector3d rhs =
        spring - inertia_dot * omega - inertia * (bd * e2dot + wd * n + w * ndot);
    Eigen::Matrix3d lhs;
    lhs.col(0) = inertia * ex;
    lhs.col(1) = inertia * e2;
    lhs.col(2) = drive_about_fixed_axis ? Eigen::Vector3d(-Eigen::Vector3d::UnitZ())
                                        : Eigen::Vector3d(-ex.cross(e2).normalized());
    const Eigen::Vector3d sol = lhs.partialPivLu().solve(rhs);
    d[4] = ad;
    d[5] = bd;
    d[6] = sol[0];
    d[7] = sol[1];
    d[8] = w;
    return d;
  }

  State integrate(State s, double t_end, double h) const {
    double t = 0;
    const int n = static_cast<int>(std::round(t_end / h));
    for (int i = 0; i < n; ++i, t += h) {
      const State k1 = derivative(t, s), k2 = derivative(t + h / 2, s + h / 2 * k1),
                  k3 = derivative(t + h / 2, s + h / 2 * k2), k4 = derivative(t + h, s + h * k3);
      s += h / 6 * (k1 + 2 * k2 + 2 * k3 + k4);
    }
    return s;
  }
};

// The spin-down both rigid-body references integrate: Ω from 600 rad/s to 0 in 0.2 s
// (Ω̇ = −3000 rad/s²): Ip Ω̇ is 20 % of the tilt stiffness kr, and the unbalance's Ω̇ part is 1.7 %
// of UΩ² at the start and dominant near rest. Tilt started at 1e-5 rad so that the rigid-body
// equations are linear to 1e-5. Newmark at h = 5e-6 s vs RK4 at 1e-6 s: (ωh)²/12 ≤ 1e-6 per
// radian over ~60 rad; tolerance 1e-4 of the peak amplitudes. To t = 0.25 s, past the corner at
// t1 = 0.2 s where Ω̇ jumps to 0.
struct SpinDownCase {
  double m = 20.0, mu = 0.05, e = 0.1, ip = 0.35, id = 0.2, k = 2e6, kr = 5000;
  double w0 = 600, t1 = 0.2, t_end = 0.25;

  // The reference's state at t_end, its drive torque about the fixed z axis or on φ alone.
  RigidDiskReference::State reference_final(bool drive_about_fixed_axis) const {
    const double w = w0, stop = t1;
    auto speed = [=](double t) { return t < stop ? w * (1 - t / stop) : 0.0; };
    auto accel = [=](double t) { return t < stop ? -w / stop : 0.0; };
    const RigidDiskReference reference{m, mu, e,     ip,    id,
                                       k, kr, speed, accel, drive_about_fixed_axis};
    RigidDiskReference::State s0 = RigidDiskReference::State::Zero();
    s0[4] = 1e-5;
    return reference.integrate(s0, t_end, 1e-6);
  }
  RotorModel model() const { return disk_on_springs(m + mu, ip, id, k, 0.0, kr); }
  // rubdyn's final state with these matrices.
  Vector final_state(const LinearRotorSystem& linear) const {
    LoadSet loads;
    loads.unbalances.push_back({0, mu * e, 0.0, 0.0});
    TransientSettings s;
    s.duration = t_end;
    s.control.time_step = 5e-6;
    s.initial = TransientSettings::Initial::Given;
    s.q0 = Vector::Zero(6);
    s.q0[3] = 1e-5;
    s.v0 = Vector::Zero(6);
    s.probe_nodes = {0};
    // On one node the tilt is a block of its own that no load reaches: it must be declared moving.
    const std::vector<Index> tilt = {3, 4};
    const RotorTransientSystem system(linear, SpeedProfile::spin_down(w0, 0.0, t1), loads, {},
                                      tilt);
    const TransientResult got = run_transient(model(), system, s);
    EXPECT_EQ(got.status, TransientResult::Status::Completed);
    return got.final_state.q;
  }
};

// rubdyn's final state against the reference's, to 1e-4 of the peaks (1e-5 rad on the tilt).
void expect_matches(const Vector& q, const RigidDiskReference::State& want) {
  const double lateral_scale = std::max(std::abs(want[0]), std::abs(want[1]));
  EXPECT_NEAR(q[0], want[0], 1e-4 * lateral_scale);
  EXPECT_NEAR(q[1], want[1], 1e-4 * lateral_scale);
  const double tilt_scale = 1e-5;
  EXPECT_NEAR(q[3], want[4], 1e-4 * tilt_scale);  // rx = α
  EXPECT_NEAR(q[4], want[5], 1e-4 * tilt_scale);  // ry = β
}

double tilt_miss(const Vector& q, const RigidDiskReference::State& want) {
  return std::hypot(q[3] - want[4], q[4] - want[5]);
}

TEST(TransientSpinDown, OmegaDotTermsMatchAnIndependentRigidBodyIntegration) {
  const SpinDownCase c;
  const RigidDiskReference::State want = c.reference_final(true);
  const LinearRotorSystem linear = build_linear_system(c.model());
  expect_matches(c.final_state(linear), want);
  // The same run without the Ω̇ Kst term must miss the reference by much more than the tolerance.
  LinearRotorSystem without = linear;
  without.spin_acceleration.setZero();
  EXPECT_GT(tilt_miss(c.final_state(without), want), 100 * 1e-4 * 1e-5);
}

// The Lalanne–Ferraris form (Kst = A, the rx rows' part of G) against the same rigid body driven
// by a torque that works on the spin angle alone, the Lagrangian setting of that form. Same
// case, steps and tolerances. The fixed-axis form misses this reference by far more: the two are
// different physics, each exact for its own drive.
TEST(TransientSpinDown, TheLalanneFerrarisFormMatchesTheRigidBodyDrivenOnItsSpinAngle) {
  const SpinDownCase c;
  const RigidDiskReference::State want = c.reference_final(false);
  const LinearRotorSystem lalanne =
      build_linear_system(c.model(), {SpinAccelerationForm::LalanneFerraris});
  expect_matches(c.final_state(lalanne), want);
  EXPECT_GT(tilt_miss(c.final_state(build_linear_system(c.model())), want), 100 * 1e-4 * 1e-5);
  // The disk's Kst: Ip in the rx row and ry column only.
  const Matrix kst = Matrix(lalanne.spin_acceleration);
  EXPECT_EQ(kst(3, 4), c.ip);
  EXPECT_EQ(kst.cwiseAbs().sum(), c.ip);
}

}  // namespace
}  // namespace rubdyn

namespace rubdyn {
namespace {

TEST(TransientInitialConditions, StaticEquilibriumUnderGravityStaysAtRest) {
  // Started from the static deflection under gravity (initial = "static") and with no other load
  // the rotor must not move: |q(t) − q_static| ≤ 1e-9 |q_static| over 0.02 s (round-off only; a
  // start from rest would swing by the full static deflection). The static state must equal
  // `rubdyn static --gravity` (K q = M g) to 1e-12.
  const RotorModel undamped =
      read_model_file(std::string(RUBDYN_EXAMPLES_DIR) + "/reference_rotor/rotor.toml");
  const RotorModel model(undamped.name(), undamped.units(), undamped.nodes(), undamped.elements(),
                         StructuralDamping{0.02, std::nullopt});
  const LinearRotorSystem linear = build_linear_system(model);
  LoadSet loads;
  loads.gravity = Eigen::Vector3d(0, -standard_gravity(model.units()), 0);
  const RotorTransientSystem system(linear, SpeedProfile::constant(rpm_to_rad_s(3000)), loads, {});
  TransientSettings s;
  s.duration = 0.02;
  s.control.time_step = 1e-5;
  s.initial = TransientSettings::Initial::Static;
  s.probe_nodes = {model.node_index(1)};
  const TransientResult r = run_transient(model, system, s);
  ASSERT_EQ(r.status, TransientResult::Status::Completed);
  const Vector q_static = static_deflection(model, linear, gravity_load(linear, loads.gravity));
  const double tip = q_static[global_dof(model.node_index(1), Dof::Uy)];
  EXPECT_LT(tip, 0.0);
  EXPECT_NEAR(r.probe_displacement[0](0, 1), tip, 1e-12 * std::abs(tip));
  for (Index k = 0; k < r.probe_displacement[0].rows(); ++k)
    EXPECT_NEAR(r.probe_displacement[0](k, 1), tip, 1e-9 * std::abs(tip));
}

}  // namespace
}  // namespace rubdyn

namespace rubdyn {
namespace {

TEST(TransientBreakpoints, SuddenOnsetKeepsSecondOrderAccuracy) {
  // An unbalance appearing at t_on = 0.0123 s (a breakpoint the steps land on): the step ending
  // there must use the force before the jump and the next one restart after it, else the jump
  // costs an impulse F h / 2 and the error drops to first order. Errors at t = 0.05 s against
  // h = 1e-6 s for h = 2e-4 and 1e-4 s: observed order ≥ 1.8 (2 expected).
  const RotorModel model = disk_on_springs(10.0, 0.02, 0.01, 1e6, 300.0, 1e5);
  const LinearRotorSystem linear = build_linear_system(model);
  LoadSet loads;
  loads.unbalances.push_back({0, 1e-3, 0.4, 0.0123});
  auto tip = [&](double h) {
    const RotorTransientSystem system(linear, SpeedProfile::constant(400.0), loads, {});
    TransientSettings s;
    s.duration = 0.05;
    s.control.time_step = h;
    s.probe_nodes = {0};
    return run_transient(model, system, s).final_state.q[0];
  };
  const double reference = tip(1e-6);
  const double e1 = std::abs(tip(2e-4) - reference), e2 = std::abs(tip(1e-4) - reference);
  EXPECT_GT(std::log2(e1 / e2), 1.8) << e1 << " " << e2;
}

}  // namespace
}  // namespace rubdyn
