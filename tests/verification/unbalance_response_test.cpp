// Steady-state unbalance response (analysis/unbalance_response.hpp) against closed forms:
// - the damped Jeffcott rotor of tests/data/reference_cases/closed_form_jeffcott_unbalance.json,
//   which the model below reproduces exactly (a rigid disk on a grounded spring-damper: the ux and
//   uy equations are m ẍ + c ẋ + k x = f, with nothing else coupled to them), so only round-off
//   separates the two: 1e-9 relative is asked;
// - the orbit of an isotropic rotor under unbalance is a forward circle;
// - the damped reference rotor (theory.md §8.1, modal ζ = 2 %) peaks at its first forward critical
//   speed (not the backward one) and passes 90° of phase lag there;
// - the sparse complex LU agrees with a dense solve of the same matrices;
// - the frequency response to a fixed-direction force: the Jeffcott receptance 1/(k − mω² + icω)
//   to 1e-9; the unbalance response is its synchronous case; at speed it peaks at both whirls;
// - the load the Jeffcott rotor's support transmits is (k + iΩc) X, X the closed form's
//   amplitude, to the same 1e-9; its force orbit is a forward circle of that radius.
#include <fmt/format.h>
#include <gtest/gtest.h>

#include <Eigen/Dense>
#include <cmath>
#include <fstream>
#include <limits>
#include <numbers>
#include <sstream>

#include "rubdyn/analysis/campbell.hpp"
#include "rubdyn/analysis/modal_analysis.hpp"
#include "rubdyn/analysis/support_loads.hpp"
#include "rubdyn/analysis/unbalance_response.hpp"
#include "rubdyn/core/units.hpp"
#include "rubdyn/elements/rigid_disk.hpp"
#include "rubdyn/elements/spring_damper.hpp"
#include "rubdyn/io/model_reader.hpp"
#include "rubdyn/io/unbalance_output.hpp"
#include "support/reference_case.hpp"

namespace rubdyn {
namespace {

// The model is the closed form's 2-DOF system exactly; a 1×1 complex solve per direction loses
// a few ulps times the condition number of k − mΩ² + icΩ relative to its largest term, at most
// ~1/(2ζ) = 10 here: ~1e-14. 1e-9 leaves room and still catches any sign or factor error.
constexpr double kJeffcottRelative = 1e-9;

// A rigid disk of mass m on a grounded support with kxx = kyy = k and cxx = cyy = c. The axial,
// tilt and torsion DOFs carry the disk's inertias and stiff springs only to keep M and K
// positive definite; no matrix couples them to ux or uy, so the lateral translations are exactly
// m ẍ + c ẋ + k x = f_x and m ÿ + c ẏ + k y = f_y.
// With ky given, the support is anisotropic (kxx = k, kyy = ky).
RotorModel jeffcott_rotor(double m, double k, double c, double ky = 0) {
  std::vector<std::shared_ptr<const Element>> elements;
  elements.push_back(std::make_shared<RigidDisk>(0, DiskProperties{m, 1e-3, 1e-3}));
  SupportCoefficients s;
  for (int i = 0; i < 6; ++i) s.stiffness(i, i) = k;
  if (ky > 0) s.stiffness(1, 1) = ky;
  s.damping(0, 0) = s.damping(1, 1) = c;
  elements.push_back(std::make_shared<SpringDamper>(0, s));
  return RotorModel("Jeffcott", UnitSystem::SI, {{1, 0.0}}, std::move(elements), NoDamping{});
}

class UnbalanceJeffcott : public ::testing::Test {
 protected:
  nlohmann::json ref = test::load_reference_case("closed_form_jeffcott_unbalance.json");
  double m = ref["model"]["m_kg"].get<double>();
  double e = ref["model"]["e_m"].get<double>();
  double wn = ref["model"]["wn_rad_s"].get<double>();
  LinearRotorSystem sys = build_linear_system(
      jeffcott_rotor(m, ref["model"]["k_N_m"].get<double>(), ref["model"]["c_Ns_m"].get<double>()));
  // U = m e (kg·m) at φ = 0.
  std::vector<Unbalance> unbalance{{0, m* e, 0.0, 0.0}};

  std::vector<double> speeds() const {
    std::vector<double> s;
    for (const auto& r : ref["expected"]["r"]) s.push_back(r.get<double>() * wn);
    return s;
  }
};

TEST_F(UnbalanceJeffcott, AmplitudeAndPhaseLagMatchTheClosedForm) {
  const UnbalanceResponse r = unbalance_response(sys, unbalance, speeds());
  const auto& want_a = ref["expected"]["A_m"];
  const auto& want_phase = ref["expected"]["phase_deg"];
  for (std::size_t k = 0; k < r.speeds.size(); ++k) {
    SCOPED_TRACE(::testing::Message() << "r = " << ref["expected"]["r"][k].get<double>());
    const NodeOrbit o = node_orbit(r.amplitudes[k], 0, 0.0);
    const double a = want_a[k].get<double>(), phase = want_phase[k].get<double>();
    RecordProperty(fmt::format("amplitude_m_r{}", k), fmt::format("{:.12e}", o.amplitude_x));
    RecordProperty(fmt::format("phase_deg_r{}", k), fmt::format("{:.12f}", o.phase_lag_x_deg));
    RecordProperty(fmt::format("amplitude_relative_error_r{}", k),
                   fmt::format("{:.2e}", std::abs(o.amplitude_x - a) / a));
    RecordProperty(fmt::format("phase_error_deg_r{}", k),
                   fmt::format("{:.2e}", std::abs(o.phase_lag_x_deg - phase)));
    EXPECT_NEAR(o.amplitude_x, a, kJeffcottRelative * a);
    EXPECT_NEAR(o.amplitude_y, a, kJeffcottRelative * a);
    EXPECT_NEAR(o.phase_lag_x_deg, phase, kJeffcottRelative * std::max(1.0, phase));
    EXPECT_NEAR(o.phase_lag_y_deg, phase, kJeffcottRelative * std::max(1.0, phase));
  }
}

TEST_F(UnbalanceJeffcott, PeakAmplitudeAtTheDampedPeakRatio) {
  // A_max = e / (2ζ√(1−ζ²)) at r_peak = 1/√(1−2ζ²), both from the JSON.
  const double w = ref["expected"]["r_peak"].get<double>() * wn;
  const UnbalanceResponse r = unbalance_response(sys, unbalance, {w});
  const double want = ref["expected"]["A_max_m"].get<double>();
  EXPECT_NEAR(node_orbit(r.amplitudes[0], 0, 0.0).amplitude_x, want, kJeffcottRelative * want);
  // And it is a maximum: 0.1 % either side gives less.
  const UnbalanceResponse side = unbalance_response(sys, unbalance, {0.999 * w, 1.001 * w});
  for (const ComplexVector& q : side.amplitudes) EXPECT_LT(node_orbit(q, 0, 0.0).amplitude_x, want);
}

TEST_F(UnbalanceJeffcott, IsotropicOrbitIsAForwardCircleWithMajorAxisEqualToAmplitude) {
  const UnbalanceResponse r = unbalance_response(sys, unbalance, speeds());
  for (std::size_t k = 0; k < r.speeds.size(); ++k) {
    const NodeOrbit o = node_orbit(r.amplitudes[k], 0, 0.0);
    // Y = −iX to round-off (x and y are solved as two identical 1×1 systems): the backward
    // circle vanishes relative to the forward one to ~1e-16; 1e-12 asked.
    EXPECT_LE(std::abs(o.backward), 1e-12 * std::abs(o.forward));
    EXPECT_NEAR(std::abs(o.forward), o.amplitude_x, 1e-12 * o.amplitude_x);
    EXPECT_NEAR(o.major_semi_axis, o.amplitude_x, 1e-12 * o.amplitude_x);
    EXPECT_NEAR(o.minor_semi_axis, o.major_semi_axis, 1e-12 * o.major_semi_axis);
    EXPECT_NEAR(o.whirl_ratio, 1.0, 1e-12);
  }
}

TEST_F(UnbalanceJeffcott, AnisotropicOrbitSemiAxesMatchTheSampledEllipse) {
  // kxx = 0.8 k, kyy = 1.2 k: x and y resonate at 0.894 and 1.095 ωn. The semi-axes from the
  // circular decomposition are checked against the extremes of |(x(t), y(t))| sampled over one
  // period, which needs no decomposition at all. N = 20000 samples miss an extreme by at most
  // ½ |r''| (π/N)² ≤ a (π/N)² ≈ 2.5e-8 a: 1e-7 relative is asked.
  const double k = ref["model"]["k_N_m"].get<double>();
  const LinearRotorSystem aniso = build_linear_system(
      jeffcott_rotor(m, 0.8 * k, ref["model"]["c_Ns_m"].get<double>(), 1.2 * k));
  // Below both, between them and above both resonances.
  const std::vector<double> ratios{0.5, 1.0, 2.0};
  std::vector<double> speeds;
  for (double r : ratios) speeds.push_back(r * wn);
  const UnbalanceResponse r = unbalance_response(aniso, unbalance, speeds);
  for (std::size_t j = 0; j < speeds.size(); ++j) {
    SCOPED_TRACE(::testing::Message() << "r = " << ratios[j]);
    const NodeOrbit o = node_orbit(r.amplitudes[j], 0, 0.0);
    constexpr int kSamples = 20000;
    double rmax = 0, rmin = std::numeric_limits<double>::infinity();
    for (int n = 0; n < kSamples; ++n) {
      const Complex e = std::polar(1.0, 2 * std::numbers::pi * n / kSamples);
      const double radius = std::hypot((o.x * e).real(), (o.y * e).real());
      rmax = std::max(rmax, radius);
      rmin = std::min(rmin, radius);
    }
    EXPECT_NEAR(o.major_semi_axis, rmax, 1e-7 * rmax);
    EXPECT_NEAR(o.minor_semi_axis, rmin, 1e-7 * rmax);
    // Between the two resonances the x response lags by more than 90° and the y response by
    // less, so the orbit turns against the spin: the classic backward whirl of an anisotropic
    // rotor under unbalance. Outside that band it is forward.
    if (ratios[j] == 1.0)
      EXPECT_LT(o.whirl_ratio, 0.0);
    else
      EXPECT_GT(o.whirl_ratio, 0.0);
  }
  // At r = 1 in closed form (units of U Ω²/k): X = 1/(−0.2 + 0.1i), Y = −i/(0.2 + 0.1i), so
  // (X + iY)/2 = −2i and (X − iY)/2 = −4: |forward| = 2, |backward| = 4. ζ = 0.05 gives
  // cΩ/k = 2ζ = 0.1 exactly (c and ωn from the JSON); 1e-9 relative, as for the isotropic case.
  const double scale = m * e * wn * wn / k;
  const NodeOrbit o = node_orbit(r.amplitudes[1], 0, 0.0);
  EXPECT_NEAR(std::abs(o.forward), 2 * scale, kJeffcottRelative * 2 * scale);
  EXPECT_NEAR(std::abs(o.backward), 4 * scale, kJeffcottRelative * 4 * scale);
}

TEST_F(UnbalanceJeffcott, UnbalancesSuperposeAndTheirPhaseTurnsTheResponse) {
  // U at 0° plus U at 90° is √2 U at 45°: linearity and the e^{iφ} of the force. The response
  // lag read against the 45° unbalance equals that of a single unbalance at 0°. Round-off only:
  // 1e-12.
  const double w = wn;  // r = 1
  const double u = m * e;
  const UnbalanceResponse pair =
      unbalance_response(sys, {{0, u, 0.0, 0.0}, {0, u, std::numbers::pi / 2, 0.0}}, {w});
  const UnbalanceResponse single =
      unbalance_response(sys, {{0, std::sqrt(2.0) * u, std::numbers::pi / 4, 0.0}}, {w});
  EXPECT_LE((pair.amplitudes[0] - single.amplitudes[0]).norm(),
            1e-12 * single.amplitudes[0].norm());
  const NodeOrbit turned = node_orbit(single.amplitudes[0], 0, std::numbers::pi / 4);
  const NodeOrbit plain = node_orbit(unbalance_response(sys, unbalance, {w}).amplitudes[0], 0, 0.0);
  EXPECT_NEAR(turned.phase_lag_x_deg, plain.phase_lag_x_deg, 1e-10);
  EXPECT_NEAR(turned.phase_lag_y_deg, plain.phase_lag_y_deg, 1e-10);
  EXPECT_NEAR(turned.amplitude_x, std::sqrt(2.0) * plain.amplitude_x, 1e-12 * turned.amplitude_x);
}

TEST_F(UnbalanceJeffcott, AtRestThereIsNoResponse) {
  const UnbalanceResponse r = unbalance_response(sys, unbalance, {0.0});
  EXPECT_EQ(r.amplitudes[0].norm(), 0.0);
}

TEST_F(UnbalanceJeffcott, BadInputIsRejected) {
  EXPECT_THROW(unbalance_response(sys, {{7, 1.0, 0.0, 0.0}}, {1.0}), ModelError);
  EXPECT_THROW(unbalance_response(sys, unbalance, {-1.0}), ModelError);
}

// The reference rotor (examples/reference_rotor/rotor.toml) with modal damping ζ = 2 % instead
// of "none".
RotorModel damped_reference_rotor() {
  const std::string path = std::string(RUBDYN_EXAMPLES_DIR) + "/reference_rotor/rotor.toml";
  std::ifstream in(path);
  if (!in) throw std::runtime_error("cannot open " + path);
  std::stringstream text;
  text << in.rdbuf();
  std::string s = text.str();
  const std::string none = "model = \"none\"";
  const std::size_t at = s.find(none, s.find("[damping]"));
  if (at == std::string::npos) throw std::runtime_error("no [damping] model = \"none\" in " + path);
  s.replace(at, none.size(), "model = \"modal\"\nzeta = 0.02");
  return read_model_string(s, "rotor.toml with modal damping 2 %");
}

class UnbalanceReferenceRotor : public ::testing::Test {
 protected:
  RotorModel model = damped_reference_rotor();
  LinearRotorSystem sys = build_linear_system(model);
  Index disk = model.node_index(1);
  // docs/theory.md §8.1: U = 0.2 lbf·s² at the disk.
  std::vector<Unbalance> unbalance{{disk, 0.2, 0.0, 0.0}};
};

TEST_F(UnbalanceReferenceRotor, PeaksAtTheFirstForwardCriticalWithNinetyDegreesOfLag) {
  CampbellOptions options;
  for (int k = 0; k <= 60; ++k) options.speeds.push_back(rpm_to_rad_s(100.0 * k));
  options.modes = 4;
  const CampbellResult c = campbell_diagram(ModalSolver(sys, {}), options);
  double forward = NAN, backward = NAN;
  for (const CriticalSpeed& cs : c.critical_speeds) {
    if (cs.kind != ModeKind::Lateral) continue;
    if (cs.whirl == Whirl::Forward && std::isnan(forward)) forward = cs.speed;
    if (cs.whirl == Whirl::Backward && std::isnan(backward)) backward = cs.speed;
  }
  ASSERT_FALSE(std::isnan(forward));
  ASSERT_FALSE(std::isnan(backward));

  // 1-rpm steps over 2500…3500 rpm: the peak is located to 0.5 rpm (0.02 %).
  std::vector<double> speeds;
  for (int rpm = 2500; rpm <= 3500; ++rpm) speeds.push_back(rpm_to_rad_s(rpm));
  const UnbalanceResponse r = unbalance_response(sys, unbalance, speeds);
  const ResponsePeak peak = peak_response(r, disk);
  const NodeOrbit at_critical =
      node_orbit(unbalance_response(sys, unbalance, {forward}).amplitudes[0], disk, 0.0);
  RecordProperty("first_forward_critical_rpm", fmt::format("{:.3f}", rad_s_to_rpm(forward)));
  RecordProperty("first_backward_critical_rpm", fmt::format("{:.3f}", rad_s_to_rpm(backward)));
  RecordProperty("peak_rpm", fmt::format("{:.3f}", rad_s_to_rpm(peak.speed)));
  RecordProperty("peak_major_semi_axis_in", fmt::format("{:.6e}", peak.major_semi_axis));
  RecordProperty("phase_lag_at_critical_deg", fmt::format("{:.4f}", at_critical.phase_lag_x_deg));
  // Dominated by the 1F mode, the disk's response peaks like a damped oscillator: at
  // r = 1/√(1−2ζ²) ≈ 1.0004 of the mode's natural frequency, itself √(1−ζ²) ≈ 1.0002 times the
  // damped frequency that defines the critical speed, so ≈ 0.06 % above it. 1 % is asked, and
  // the backward critical (≈ 4.6 % lower) lies outside it.
  EXPECT_NEAR(peak.speed, forward, 0.01 * forward);
  EXPECT_GT(std::abs(peak.speed - backward), 0.01 * forward);
  // Phase lag at the critical speed: a damped oscillator passes 90° at its natural frequency,
  // where the slope is dφ/dr ≈ 1/ζ = 50 rad; the ≈ 0.02 % between ωn and ωd moves it ≈ 0.6°.
  // The other modes add a quasi-static part ≲ 10 % of the static deflection against a resonant
  // part 1/(2ζ) = 25 times it: ≲ 0.25°. 2° covers both with margin.
  EXPECT_NEAR(at_critical.phase_lag_x_deg, 90.0, 2.0);
  EXPECT_NEAR(at_critical.phase_lag_y_deg, 90.0, 2.0);
  // An isotropic rotor is driven only forward: the backward circle vanishes at every speed, so
  // the backward mode is not excited and nothing peaks at its critical. The modal damping of the
  // repeated pairs at rest is isotropic to round-off (~1e-12 relative); 1e-8 asked.
  for (const ComplexVector& q : r.amplitudes) {
    const NodeOrbit o = node_orbit(q, disk, 0.0);
    EXPECT_LE(std::abs(o.backward), 1e-8 * std::abs(o.forward));
  }
}

TEST_F(UnbalanceReferenceRotor, SparseLuMatchesADenseSolve) {
  // Near the critical, where the dynamic stiffness is worst conditioned.
  const double w = rpm_to_rad_s(3000.0);
  const UnbalanceResponse r = unbalance_response(sys, unbalance, {w});
  const Complex i(0.0, 1.0);
  const ComplexMatrix a =
      Matrix(sys.stiffness).cast<Complex>() - (w * w) * Matrix(sys.mass).cast<Complex>() +
      (i * w) * (Matrix(sys.damping) + w * Matrix(sys.gyroscopic)).cast<Complex>();
  const ComplexVector f = unbalance_force_amplitude(sys.size(), unbalance, w);
  const ComplexVector q = a.fullPivLu().solve(f);
  RecordProperty("relative_difference",
                 fmt::format("{:.3e}", (r.amplitudes[0] - q).norm() / q.norm()));
  // Both are backward-stable solves; the difference is κ·ε in the worst case, and κ is large
  // here (clamp springs 1e10 against the shaft), but the response is carried by the disk DOFs,
  // which are well determined: observed ~1e-12. 1e-10 asked.
  EXPECT_LE((r.amplitudes[0] - q).norm(), 1e-10 * q.norm());
  // The sparse dynamic stiffness is the same matrix.
  EXPECT_LE((ComplexMatrix(synchronous_dynamic_stiffness(sys, w)) - a).norm(), 1e-15 * a.norm());
}

TEST(FrequencyResponse, JeffcottReceptanceIsOneOverTheDynamicStiffness) {
  // A unit force on ux: X = 1 / (k − m ω² + i c ω), the other DOFs at rest (uncoupled).
  const double m = 10.0, k = 1e6, c = 316.0;
  const RotorModel model = jeffcott_rotor(m, k, c);
  const std::vector<double> w{0.0, 100.0, std::sqrt(k / m), 600.0};
  const FrequencyResponse r = frequency_response(build_linear_system(model), 0.0,
                                                 {{global_dof(0, Dof::Ux), Complex(1.0, 0.0)}}, w);
  ASSERT_EQ(r.amplitudes.size(), w.size());
  for (std::size_t i = 0; i < w.size(); ++i) {
    const Complex expected = 1.0 / Complex(k - m * w[i] * w[i], c * w[i]);
    const Complex got = r.amplitudes[i][global_dof(0, Dof::Ux)];
    EXPECT_LT(std::abs(got - expected), kJeffcottRelative * std::abs(expected)) << w[i];
    EXPECT_EQ(r.amplitudes[i][global_dof(0, Dof::Uy)], Complex(0.0));
  }
}

TEST_F(UnbalanceReferenceRotor, UnbalanceIsTheSynchronousFrequencyResponse) {
  // The unbalance's force F_x = U Ω² e^{iφ}, F_y = −i U Ω² e^{iφ} applied as fixed-direction forces
  // at ω = Ω gives the unbalance response: the same equations, so to round-off (1e-12 relative).
  for (double rpm : {1000.0, 2900.0, 5000.0}) {
    const double w = rpm_to_rad_s(rpm);
    const Complex f = 0.2 * w * w;
    const FrequencyResponse fr = frequency_response(
        sys, w, {{global_dof(disk, Dof::Ux), f}, {global_dof(disk, Dof::Uy), Complex(0, -1) * f}},
        {w});
    const ComplexVector q = unbalance_response(sys, unbalance, {w}).amplitudes[0];
    EXPECT_LT((fr.amplitudes[0] - q).norm(), 1e-12 * q.norm()) << rpm;
  }
}

TEST_F(UnbalanceReferenceRotor, AFixedForceAtSpeedExcitesBothWhirlDirections) {
  // Spinning at 6000 rpm, a force in the fixed x direction drives the forward and the backward
  // first modes alike (a line is the sum of two opposite circles): the disk's response peaks
  // at both whirl frequencies of that speed (~5 Hz apart). Within ±1 Hz of each, in 0.1 Hz steps,
  // the peak is found within 0.2 Hz (the damped peak lies ζ² ≈ 4e-4 away from ωd, ~0.02 Hz).
  const double spin = rpm_to_rad_s(6000.0);
  const ModalResult modes = ModalSolver(sys, {}).solve(spin);
  std::vector<double> whirl;  // the damped frequencies of 1B and 1F at 6000 rpm
  for (const Mode& m : modes.modes)
    if (m.kind == ModeKind::Lateral && (m.whirl == Whirl::Forward || m.whirl == Whirl::Backward) &&
        whirl.size() < 2)
      whirl.push_back(m.damped_frequency);
  ASSERT_EQ(whirl.size(), 2u);
  for (double wd : whirl) {
    std::vector<double> w;
    for (int j = -10; j <= 10; ++j) w.push_back(wd + 2 * std::numbers::pi * 0.1 * j);
    const FrequencyResponse r =
        frequency_response(sys, spin, {{global_dof(disk, Dof::Ux), Complex(1.0, 0.0)}}, w);
    std::size_t best = 0;
    for (std::size_t i = 0; i < w.size(); ++i)
      if (std::abs(r.amplitudes[i][global_dof(disk, Dof::Ux)]) >
          std::abs(r.amplitudes[best][global_dof(disk, Dof::Ux)]))
        best = i;
    EXPECT_GT(best, 0u);  // a peak inside the window, not its edge
    EXPECT_LT(best, w.size() - 1);
    EXPECT_NEAR(w[best], wd, 2 * std::numbers::pi * 0.2) << rad_s_to_hz(wd) << " Hz";
  }
  EXPECT_THROW(frequency_response(sys, -1.0, {{0, Complex(1.0)}}, {1.0}), ModelError);
  EXPECT_THROW(frequency_response(sys, spin, {}, {1.0}), ModelError);
  EXPECT_THROW(frequency_response(sys, spin, {{sys.size(), Complex(1.0)}}, {1.0}), ModelError);
}

TEST(UnbalanceSupportLoads, JeffcottSupportTransmitsItsSpringAndDamperForce) {
  // m ẍ + c ẋ + k x = U Ω² cos Ωt: X = U Ω² / (k − m Ω² + i c Ω); the support carries
  // (k + i c Ω) X on x and −i times that on y (the forward circle of the unbalance force).
  const double m = 10.0, k = 1e6, c = 316.0, u = 1e-3;
  const RotorModel model = jeffcott_rotor(m, k, c);
  const std::vector<double> speeds{100.0, std::sqrt(k / m), 600.0};
  const UnbalanceResponse r =
      unbalance_response(build_linear_system(model), {{0, u, 0.0, 0.0}}, speeds);
  const std::vector<SupportLoadPath> supports = support_load_paths(model);
  ASSERT_EQ(supports.size(), 1u);
  EXPECT_EQ(supports[0].name, "support_node_1");
  for (std::size_t i = 0; i < speeds.size(); ++i) {
    const double w = speeds[i];
    const Complex x = u * w * w / Complex(k - m * w * w, c * w);
    const Complex fx = Complex(k, c * w) * x;
    const auto load = support_load_amplitude(supports[0], r.amplitudes[i], w);
    EXPECT_LT(std::abs(load[0] - fx), kJeffcottRelative * std::abs(fx)) << w;
    EXPECT_LT(std::abs(load[1] - Complex(0, -1) * fx), kJeffcottRelative * std::abs(fx)) << w;
    const SupportLoadOrbits o = support_load_orbits(load, 0.0);
    EXPECT_NEAR(o.force.major_semi_axis, std::abs(fx), kJeffcottRelative * std::abs(fx));
    EXPECT_NEAR(o.force.whirl_ratio, 1.0, 1e-12);  // forward circle
  }
}

// A Jeffcott rotor's response at rest, below and at resonance, reported at its one node.
class UnbalanceOutput : public ::testing::Test {
 protected:
  RotorModel model = jeffcott_rotor(10.0, 1e6, 316.0);
  UnbalanceResponse r =
      unbalance_response(build_linear_system(model), {{0, 1e-3, 0.0, 0.0}}, {0.0, 100.0, 316.0});
  UnbalanceReport report{&model, &r, {0}, 0.0, {}, {}};
};

TEST_F(UnbalanceOutput, SupportCsvHasOneRowPerSpeedAndSupport) {
  const std::string csv = unbalance_supports_csv(report);
  EXPECT_EQ(csv.substr(0, csv.find('\n')),
            "speed_rpm,speed_rad_s,support,node,fx_amplitude_N,fx_phase_lag_deg,fy_amplitude_N,"
            "fy_phase_lag_deg,radial_force_major_N,fz_amplitude_N,mx_amplitude_N*m,"
            "my_amplitude_N*m,bending_moment_major_N*m,mz_amplitude_N*m");
  EXPECT_EQ(std::count(csv.begin(), csv.end(), '\n'), 4);
  EXPECT_NE(csv.find("\n0,0,support_node_1,1,0,"), std::string::npos) << csv;  // at rest: no load
}

TEST_F(UnbalanceOutput, CsvHasOneRowPerSpeedAndProbe) {
  const std::string csv = unbalance_csv(report);
  EXPECT_EQ(csv.substr(0, csv.find('\n')),
            "speed_rpm,speed_rad_s,node,ux_amplitude_m,ux_phase_lag_deg,uy_amplitude_m,"
            "uy_phase_lag_deg,major_semi_axis_m");
  EXPECT_EQ(std::count(csv.begin(), csv.end(), '\n'), 4);
  report.probes = {3};
  EXPECT_THROW(unbalance_csv(report), ModelError);
}

}  // namespace
}  // namespace rubdyn
