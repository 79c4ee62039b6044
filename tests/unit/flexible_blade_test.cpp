// Flexible blades (theory.md §6.11): the rotating cantilever's frequencies against the published
// table, its Southwell coefficient against Rayleigh's quotient of the closed-form mode, and the
// bladed disk with flexible blades: rigid at zero deflection, tangents against central
// differences, the modal mass coupled to the disk, and bad parameters.
#include <gtest/gtest.h>

#include <cmath>
#include <numbers>

#include "rubdyn/core/error.hpp"
#include "rubdyn/interaction/bladed_disk.hpp"
#include "rubdyn/interaction/casing_ring.hpp"
#include "rubdyn/interaction/flexible_blade.hpp"
#include "rubdyn/io/study_reader.hpp"
#include "rubdyn/study/study.hpp"
#include "support/tangent_check.hpp"
#include "support/test_models.hpp"

namespace rubdyn {
namespace {

constexpr double kPi = std::numbers::pi;
using Vec2 = Eigen::Vector2d;

// A uniform blade in non-dimensional units: EI = ρA = L = 1, so ω √(ρA L⁴ / EI) = ω and the
// spin's parameter Ω √(ρA L⁴ / EI) = Ω.
BladeBeam unit_blade(double hub_radius, int elements = 24) {
  BladeBeam b;
  b.hub_radius = hub_radius;
  b.length = 1;
  b.youngs_modulus = 1;
  b.density = 1;
  b.area = 1;
  b.inertia = 1;
  b.elements = elements;
  return b;
}

TEST(BladeBeam, FlapFrequenciesMatchTheRotatingCantileverTable) {
  // First flap mode of a uniform cantilever on a hub of radius 0, ω √(ρA L⁴/EI) against the spin
  // parameter, as tabulated by Wright, Smith, Thresher & Wang (1982, "Vibration modes of
  // centrifugally stiffened beams", J. Appl. Mech. 49) to four decimals. 24 cubic elements
  // converge the first mode to about 1e-8, so the table's rounding (5e-5) is the tolerance.
  const std::vector<std::pair<double, double>> table = {{0, 3.5160}, {1, 3.6816}, {2, 4.1373},
                                                        {3, 4.7973}, {6, 7.3604}, {12, 13.1702}};
  for (const auto& [speed, omega] : table)
    EXPECT_NEAR(blade_beam_frequencies(unit_blade(0), speed, BladeBending::Flap, 1)[0], omega, 5e-5)
        << speed;
}

TEST(BladeBeam, TheTangentialModeIsTheFlapModeLessTheSpin) {
  // In the plane of rotation the spin softens by Ω² M: the same eigenvectors, λ less Ω², exactly.
  for (double speed : {0.5, 3.0, 7.0}) {
    const Vector flap = blade_beam_frequencies(unit_blade(0.3), speed, BladeBending::Flap, 3);
    const Vector tangential =
        blade_beam_frequencies(unit_blade(0.3), speed, BladeBending::Tangential, 3);
    for (Index i = 0; i < 3; ++i)
      EXPECT_NEAR(tangential[i] * tangential[i], flap[i] * flap[i] - speed * speed,
                  1e-9 * flap[i] * flap[i]);
  }
}

// Rayleigh's quotient ∫ T₁ φ'² / ∫ φ² of the closed-form first cantilever mode on a hub of
// radius r₀ (EI = ρA = L = 1), T₁ = ((r₀ + 1)² − (r₀ + x)²)/2 the tension per Ω², by Simpson's
// rule on 4000 intervals (error ~1e-13).
double closed_form_tension_quotient(double hub) {
  const double beta = 1.8751040687119611;  // cos β cosh β = −1
  const double sigma = (std::cosh(beta) + std::cos(beta)) / (std::sinh(beta) + std::sin(beta));
  const auto phi = [&](double x) {
    return std::cosh(beta * x) - std::cos(beta * x) -
           sigma * (std::sinh(beta * x) - std::sin(beta * x));
  };
  const auto slope = [&](double x) {
    return beta * (std::sinh(beta * x) + std::sin(beta * x) -
                   sigma * (std::cosh(beta * x) - std::cos(beta * x)));
  };
  const int n = 4000;
  double top = 0, bottom = 0;
  for (int i = 0; i <= n; ++i) {
    const double x = static_cast<double>(i) / n;
    const double w = (i == 0 || i == n) ? 1 : (i % 2 == 1 ? 4 : 2);
    const double tension = 0.5 * ((hub + 1) * (hub + 1) - (hub + x) * (hub + x));
    top += w * tension * slope(x) * slope(x);
    bottom += w * phi(x) * phi(x);
  }
  return top / bottom;
}

TEST(BladeBeam, TheBladesModeHasSouthwellsCoefficientAndAQuarterOfItsMassAtTheTip) {
  for (double hub : {0.0, 0.5, 1.0}) {
    const FlexibleBlade b = flexible_blade_from_beam(unit_blade(hub), 0.01);
    // The Southwell coefficient of the flap mode is Rayleigh's quotient of the tension: 1.1933
    // on a hub of radius 0 (the value quoted for a uniform blade), and it grows with the hub.
    // The tangential mode's is 1 less. The FE mode's quotient converges as h⁴: 1e-7.
    EXPECT_NEAR(b.southwell + 1, closed_form_tension_quotient(hub), 1e-7) << hub;
    if (hub == 0) {
      EXPECT_NEAR(b.southwell + 1, 1.1933, 5e-5);
    }
    EXPECT_NEAR(b.frequency, 3.5160152, 1e-6);  // (1.8751)² at rest, whatever the hub
    // The first cantilever mode normalised to its tip holds exactly a quarter of the blade's
    // mass: ∫ φ² dx = L / 4 (the FE mode's to its h⁴ error, 3e-8 here).
    EXPECT_NEAR(b.modal_mass, 0.25, 1e-7);
    EXPECT_DOUBLE_EQ(b.radial_stiffness, 1.0);  // E A / L
    EXPECT_DOUBLE_EQ(b.damping_ratio, 0.01);
    // Southwell's formula is Rayleigh's bound on the exact frequency at speed: above it, and
    // within 0.05 % at Ω = 1 (the mode's shape hardly changes there).
    const double exact =
        blade_beam_frequencies(unit_blade(hub), 1.0, BladeBending::Tangential, 1)[0];
    EXPECT_GE(b.frequency_at(1.0), exact);
    EXPECT_LT(b.frequency_at(1.0) / exact - 1, 5e-4);
  }
}

TEST(BladeBeam, BadBeamsAndBladesAreRefused) {
  BladeBeam b = unit_blade(0);
  b.inertia = 0;
  EXPECT_THROW(flexible_blade_from_beam(b, 0), ModelError);
  b = unit_blade(-1);
  EXPECT_THROW(blade_beam_frequencies(b, 0, BladeBending::Flap, 1), ModelError);
  FlexibleBlade blade{1, 100, 0.2, 1e9, 0};
  EXPECT_NO_THROW(blade.check(100));
  blade.radial_stiffness = 1e6;  // under 100 m Ω² at 100 rad/s
  EXPECT_THROW(blade.check(100), ModelError);
  blade = {1, 100, -3, 1e9, 0};  // ω₀² + S Ω² < 0 at 100 rad/s
  EXPECT_THROW(blade.check(100), ModelError);
  blade = {0, 100, 0.2, 1e9, 0};
  EXPECT_THROW(blade.check(0), ModelError);
}

// The support's Hertz disk with 12 blades, with plowing or friction, and flexible blades of
// modal mass 1e-3, 300 Hz, S = 1.2, k_r = 1e7 and 2 % damping.
BladedDiskParameters flexible_disk(bool plowing) {
  BladedDiskParameters p = test::hertz_bladed_disk(plowing, 12);
  p.flexible = FlexibleBlade{1e-3, 2 * kPi * 300, 1.2, 1e7, 0.02};
  return p;
}

// The disk's six DOFs, off centre and tilting, then the blades' deflections (a pattern of
// about 1e-3 and rates of about 0.5).
void set_state(Vector& q, Vector& v, Index size) {
  q = Vector::Zero(size);
  v = q;
  q.head<6>() << 0.21, 0.17, 0.001, 0.002, -0.001, 0.0;
  v.head<6>() << 2.0, -3.0, 0.1, 0.5, -0.7, 0.4;
  for (Index i = 6; i < size; ++i) {
    q[i] = 1e-3 * std::sin(1.7 * static_cast<double>(i));
    v[i] = 0.5 * std::cos(0.9 * static_cast<double>(i));
  }
}

TEST(FlexibleBladedDisk, AtZeroDeflectionItIsTheRigidDiskAndItsTipsTakeTheTipForces) {
  for (bool plowing : {false, true}) {
    BladedDiskParameters p = flexible_disk(plowing);
    const BladedDisk flexible("fan", 0, p);
    p.flexible.reset();
    const BladedDisk rigid("fan", 0, p);
    ASSERT_EQ(flexible.own_dof_count(), 24);
    ASSERT_EQ(flexible.local_size(), 30);
    Vector q, v;
    set_state(q, v, 30);
    q.tail<24>().setZero();
    v.tail<24>().setZero();
    const KinematicState spin{0, 0.37, 900.0, 0};
    ForceContribution a, b;
    flexible.evaluate(spin, q, v, a);
    rigid.evaluate(spin, Vector(q.head<6>()), Vector(v.head<6>()), b);
    ASSERT_GE(b.contacts, 2);
    EXPECT_EQ(a.contacts, b.contacts);
    const double tol = 1e-12 * b.force.cwiseAbs().maxCoeff();
    for (int i = 0; i < 6; ++i) EXPECT_NEAR(a.force[i], b.force[i], tol) << i;
    EXPECT_NEAR(a.dissipated_power, b.dissipated_power, 1e-12 * std::abs(b.dissipated_power));
    // The tips take the in-plane tip forces, which add up to the disk's in-plane force.
    Vec2 tips = Vec2::Zero();
    for (int j = 0; j < 12; ++j) tips += a.force.segment<2>(6 + 2 * j);
    EXPECT_NEAR(tips.x(), b.force[0], tol);
    EXPECT_NEAR(tips.y(), b.force[1], tol);
  }
}

TEST(FlexibleBladedDisk, TangentsMatchFiniteDifferences) {
  for (bool plowing : {false, true}) {
    const BladedDisk disk("fan", 0, flexible_disk(plowing));
    Vector q, v;
    set_state(q, v, disk.local_size());
    ForceContribution c;
    const KinematicState spin{0, 0.37, 900.0, 0};
    disk.evaluate(spin, q, v, c);
    ASSERT_GE(c.contacts, 2);
    test::expect_tangents_match(disk, spin, q, v, 1e-3, 1.0);
  }
  // On a casing ring too (its nodes after the disk's, the blades' after the ring's).
  std::vector<Index> nodes;
  std::vector<Vec2> positions;
  for (int k = 0; k < 16; ++k) {
    const double a = 0.1 + 2 * kPi * k / 16;
    nodes.push_back(k + 1);
    positions.emplace_back(12.0 * std::cos(a), 12.0 * std::sin(a));
  }
  BladedDiskParameters p = flexible_disk(true);
  p.casing_radius = 11.7;  // the ring's chords are inside 12
  const BladedDisk disk("fan", 0, p, CasingRing(nodes, positions));
  ASSERT_EQ(disk.first_own_dof(), 6 + 3 * 16);
  Vector q, v;
  set_state(q, v, disk.local_size());
  q.head<2>() << 1.75, 1.2;
  ForceContribution c;
  disk.evaluate({0, 0.37, 900.0, 0}, q, v, c);
  ASSERT_GE(c.contacts, 1);
  test::expect_tangents_match(disk, {0, 0.37, 900.0, 0}, q, v, 1e-3, 1.0);
}

TEST(FlexibleBladedDisk, ABladesReportedPlowingForceTakesItsPassingRate) {
  // f = D V² γ_t c r_p with V = Ω R_b + η̇ and eq. (9)'s γ_t for each blade in contact, as the
  // forces use them (here by hand from the state).
  const BladedDisk disk("fan", 0, flexible_disk(true));
  Vector q, v;
  set_state(q, v, disk.local_size());
  const KinematicState spin{0, 0.37, 900.0, 0};
  int checked = 0;
  for (int j = 0; j < 12; ++j) {
    const auto c = disk.blade_contacts(spin, q, v)[static_cast<std::size_t>(j)];
    if (!(c.penetration > 0)) continue;
    const Vec2 er(std::cos(c.angle), std::sin(c.angle)), eb(-er.y(), er.x());
    const Index own = 6 + 2 * j;
    const double eta_rate = v.segment<2>(own).dot(eb) - 900.0 * q.segment<2>(own).dot(er);
    const double speed = 900.0 * 10.0 + eta_rate;
    const double gamma = kPi / 6 - (v[4] * er.x() - v[3] * er.y()) / 900.0 -
                         (q[4] * er.y() + q[3] * er.x()) * eta_rate / (10.0 * 900.0);
    EXPECT_NEAR(c.plowing_force, 1e-4 * speed * speed * gamma * 2.0 * c.penetration,
                1e-12 * std::abs(c.plowing_force))
        << j;
    ++checked;
  }
  EXPECT_GE(checked, 2);
}

TEST(FlexibleBladedDisk, TheModalMassesAreCoupledToTheDisk) {
  const BladedDisk disk("fan", 2, flexible_disk(false));
  Matrix m = Matrix::Zero(disk.local_size(), disk.local_size());
  for (const auto& t : disk.own_mass()) m(t.row(), t.col()) += t.value();
  // ½ m |u̇ + ḋ_j|² per blade, less the ½ m |u̇|² the disk's mass holds already.
  for (int j = 0; j < 12; ++j)
    for (int k = 0; k < 2; ++k) {
      const Index own = 6 + 2 * j + k;
      EXPECT_DOUBLE_EQ(m(own, own), 1e-3);
      EXPECT_DOUBLE_EQ(m(own, k), 1e-3);
      EXPECT_DOUBLE_EQ(m(k, own), 1e-3);
    }
  EXPECT_DOUBLE_EQ(m(0, 0), 0.0);
  EXPECT_DOUBLE_EQ(m.sum(), 12 * 2 * 3e-3);
  EXPECT_FALSE(disk.axisymmetric());
  EXPECT_EQ(disk.dofs().front(), 12);  // node position 2
}

TEST(FlexibleBladedDisk, TheSpringsHoldTheTipsInTheRotatingFrame) {
  // A tip deflected along e_β (η) and along e_r (ξ), still in the rotating frame
  // (ḋ = Ω × d): the springs give −k_t(Ω) η e_β − k_r ξ e_r, and no damping force.
  BladedDiskParameters p = flexible_disk(false);
  p.casing_radius = 20;  // no contact
  const BladedDisk disk("fan", 0, p);
  const double w = 900, psi = 0.37;
  Vector q = Vector::Zero(disk.local_size()), v = q;
  const double beta = psi + 0.05;
  const Vec2 er(std::cos(beta), std::sin(beta)), eb(-er.y(), er.x());
  const Vec2 d = 2e-3 * eb + 1e-5 * er;
  q.segment<2>(6) = d;
  v.segment<2>(6) = w * Vec2(-d.y(), d.x());
  ForceContribution c;
  disk.evaluate({0, psi, w, 0}, q, v, c);
  const Vec2 expected = -p.flexible->tangential_stiffness(w) * 2e-3 * eb - 1e7 * 1e-5 * er;
  EXPECT_NEAR((c.force.segment<2>(6) - expected).norm(), 0.0, 1e-9 * expected.norm());
  EXPECT_EQ(c.contacts, 0);
  EXPECT_TRUE(c.force.head<6>().isZero());
  EXPECT_TRUE(c.force.tail(22).isZero());
  // Spinning too fast for the radial stiffness: refused, with the numbers.
  EXPECT_THROW(disk.evaluate({0, psi, 1e4, 0}, q, v, c), ModelError);
  // A Southwell coefficient that the spin turns unstable (ω₀² − 0.5 Ω² < 0 beyond 2666 rad/s).
  p.flexible->southwell = -0.5;
  const BladedDisk softening("fan", 0, p);
  EXPECT_NO_THROW(softening.evaluate({0, psi, 2000, 0}, q, v, c));
  try {
    softening.evaluate({0, psi, 2700, 0}, q, v, c);
    ADD_FAILURE() << "an unstable blade was evaluated";
  } catch (const ModelError& e) {
    EXPECT_NE(std::string(e.what()).find("Southwell coefficient -0.5"), std::string::npos)
        << e.what();
  }
}

// A study of the 10-kg disk on springs with 8 blades at R_b = 0.3 m and `blades` after them.
std::string blade_study(const std::string& blades) {
  return "title = \"blades\"\n" + test::disk_on_springs_model_table() + R"(
[speed]
profile = "constant"
rpm = 3000.0
[transient]
duration = 0.01
time_step = 1e-4
[[interaction]]
type = "bladed_disk"
name = "fan"
node = 1
blades = 8
tip_radius = 0.3
clearance = 5e-4
stiffness = 1e6
[interaction.flexible_blades]
)" + blades;
}

TEST(StudyReader, ReadsFlexibleBladesAsAModeOrAsABeam) {
  const Study mode = read_study_string(
      blade_study("modal_mass = 0.02\nfrequency_hz = 150.0\nsouthwell = 0.4\nradial_stiffness = "
                  "1e8\ndamping_ratio = 0.01\n"),
      "study.toml");
  const auto& p = std::get<BladedDiskParameters>(mode.interactions.front().parameters);
  ASSERT_TRUE(p.flexible.has_value());
  EXPECT_EQ(p.flexible->modal_mass, 0.02);
  EXPECT_NEAR(p.flexible->frequency, 2 * kPi * 150, 1e-12);
  EXPECT_EQ(p.flexible->southwell, 0.4);
  EXPECT_EQ(p.flexible->radial_stiffness, 1e8);
  EXPECT_EQ(p.flexible->damping_ratio, 0.01);
  const auto element = build_interaction(mode.interactions.front(), *mode.model);
  EXPECT_EQ(element->own_dof_count(), 16);
  // A titanium blade of 0.2 m, 40 × 4 mm: hub at 0.1 m; the beam's mode as the blade.
  const Study beam = read_study_string(
      blade_study("length = 0.2\nE = 1.1e11\ndensity = 4430.0\narea = 1.6e-4\ninertia = "
                  "2.133e-9\nelements = 16\n"),
      "study.toml");
  const auto& b = std::get<BladedDiskParameters>(beam.interactions.front().parameters);
  BladeBeam expected{0.3 - 0.2, 0.2, 1.1e11, 4430.0, 1.6e-4, 2.133e-9, 16};
  const FlexibleBlade from = flexible_blade_from_beam(expected, 0.0);
  ASSERT_TRUE(b.flexible.has_value());
  EXPECT_EQ(b.flexible->frequency, from.frequency);
  EXPECT_EQ(b.flexible->southwell, from.southwell);
  EXPECT_EQ(b.flexible->modal_mass, from.modal_mass);
  // ~ (1.875)² √(EI/(ρA L⁴)) = 3.516 · 26.3 / 2π ≈ 82 Hz, a quarter of the blade's 28 g at the tip.
  EXPECT_NEAR(from.frequency / (2 * kPi),
              3.516 * std::sqrt(1.1e11 * 2.133e-9 / (4430 * 1.6e-4 * std::pow(0.2, 4))) / (2 * kPi),
              0.01);
  EXPECT_NEAR(from.modal_mass, 0.25 * 4430 * 1.6e-4 * 0.2, 1e-6 * from.modal_mass);
  EXPECT_GT(from.southwell, 0.5);  // 0.98 on a hub of half the blade's length (0.19 on none)
}

TEST(StudyReader, FlexibleBladeErrorsNameTheKey) {
  const auto check = [](const std::string& blades, const std::string& key,
                        const std::string& words) {
    const InputError e = test::expect_study_error(blade_study(blades));
    EXPECT_EQ(e.key(), key) << e.what();
    EXPECT_NE(e.detail().find(words), std::string::npos) << e.what();
  };
  check("modal_mass = 0.02\nlength = 0.2\n", "interaction[1].flexible_blades", "exactly one");
  check("damping_ratio = 0.1\n", "interaction[1].flexible_blades", "exactly one");
  check("modal_mass = 0.02\nfrequency_hz = 150.0\nsouthwell = 0.4\n",
        "interaction[1].flexible_blades.radial_stiffness", "");
  check("length = 0.5\nE = 1e11\ndensity = 4430.0\narea = 1e-4\ninertia = 1e-9\n",
        "interaction[1].flexible_blades.length", "longer than the tip radius");
  check(
      "length = 0.2\nE = 1e11\ndensity = 4430.0\narea = 1e-4\ninertia = 1e-9\nelements = "
      "0\n",
      "interaction[1].flexible_blades.elements", "expected 1 to 10000");
  check(
      "modal_mass = 0.02\nfrequency_hz = 150.0\nsouthwell = 0.4\nradial_stiffness = 1e8\n"
      "stiffness = 1.0\n",
      "interaction[1].flexible_blades.stiffness", "");
}

}  // namespace
}  // namespace rubdyn
