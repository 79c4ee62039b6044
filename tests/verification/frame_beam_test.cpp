// The non-rotating structure's beam (FrameBeam) and fixed DOFs: a clamped cantilever of 3-D
// beam elements against the Euler–Bernoulli and rod closed forms, the same cantilever along x,
// y, z and a skew axis giving the same frequencies, and a clamp eliminated exactly.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <numbers>

#include <Eigen/Geometry>

#include "rubdyn/analysis/modal_analysis.hpp"
#include "rubdyn/analysis/static_analysis.hpp"
#include "rubdyn/core/error.hpp"
#include "rubdyn/elements/frame_beam.hpp"
#include "rubdyn/elements/node_mass.hpp"
#include "rubdyn/elements/scalar_spring.hpp"
#include "rubdyn/model/assembly.hpp"

namespace rubdyn {
namespace {

// A steel bar of 40 × 10 mm, 1 m long: I1 (bending in plane 1) is 16 times I2.
constexpr double kLength = 1.0, kWidth = 0.04, kDepth = 0.01;
constexpr double kE = 2.1e11, kNu = 0.3, kRho = 7800.0;
constexpr int kElements = 20;

Material steel() { return {"steel", kE, kE / (2 * (1 + kNu)), kRho}; }

BeamSection bar_section() {
  BeamSection s;
  s.area = kWidth * kDepth;
  s.i1 = kDepth * std::pow(kWidth, 3) / 12;  // plane 1 bends across the 40 mm width
  s.i2 = kWidth * std::pow(kDepth, 3) / 12;
  s.torsion_constant = s.i1 + s.i2;  // taken so that the torsion closed form is GJ/(ρ Ip)
  return s;
}

BeamMassOptions euler_bernoulli_mass() {
  BeamMassOptions m;
  m.rotary_inertia = false;
  m.shear_in_mass = false;
  return m;
}

// A cantilever along `axis` from the origin, clamped at its first node by fixed DOFs, with
// orientation vector `v` (plane 1 is spanned by the axis and v).
RotorModel cantilever(const Vector3& axis, const Vector3& v, BeamSection section,
                      BeamMassOptions mass = euler_bernoulli_mass()) {
  std::vector<Node> nodes;
  std::vector<std::shared_ptr<const Element>> elements;
  const Vector3 d = axis.normalized() * kLength / kElements;
  for (int i = 0; i <= kElements; ++i) {
    const Vector3 p = d * i;
    nodes.push_back({i + 1, p.z(), p.x(), p.y()});
  }
  for (int i = 0; i < kElements; ++i)
    elements.push_back(
        std::make_shared<FrameBeam>(i, i + 1, d * i, d * (i + 1), v, section, steel(), mass));
  std::vector<Index> clamp;
  for (int k = 0; k < kDofsPerNode; ++k) clamp.push_back(k);
  return RotorModel("cantilever", UnitSystem::SI, nodes, elements, NoDamping{}, {}, clamp);
}

std::vector<double> frequencies(const RotorModel& model, Index count) {
  ModalOptions options;
  options.count = count;
  const ModalResult r = ModalSolver(build_linear_system(model), options).solve(0.0);
  std::vector<double> w;
  for (const Mode& m : r.modes) {
    EXPECT_FALSE(m.rigid_body) << "a clamped cantilever has no rigid-body mode";
    w.push_back(m.natural_frequency);
  }
  return w;
}

// Euler–Bernoulli cantilever roots β_n L (Blevins, Formulas for Natural Frequency and Mode
// Shape, table 8-1).
constexpr double kBetaL[] = {1.8751040687, 4.6940911330, 7.8547574382};

double bending(double I, int n) {
  const double b = kBetaL[n] / kLength;
  return b * b * std::sqrt(kE * I / (kRho * bar_section().area));
}

double rod(double wave_speed, int n) {  // fixed–free rod: (2n − 1) π c / (2 L)
  return (2 * n - 1) * std::numbers::pi * wave_speed / (2 * kLength);
}

TEST(FrameBeam, ClampedCantileverMatchesTheClosedForms) {
  const BeamSection s = bar_section();
  const std::vector<double> got = frequencies(cantilever({1, 0, 0}, {0, 1, 0}, s), 16);
  std::vector<std::pair<double, double>> want;  // (frequency, tolerance)
  // 20 Hermite elements overestimate by about 7e-4 (βh)⁴: 5e-8, 2.1e-6 and 1.6e-5 measured for
  // modes 1-3 (h = L/20); 3e-5.
  for (int n = 0; n < 3; ++n) want.push_back({bending(s.i2, n), 3e-5});
  for (int n = 0; n < 3; ++n) want.push_back({bending(s.i1, n), 3e-5});
  // Linear bar elements with consistent mass overestimate by (kh)²/24 ≈ 2.6e-4 for the first
  // mode (k = π/2L, h = L/20); 5e-4.
  want.push_back({rod(std::sqrt(kE / kRho), 1), 5e-4});
  const double G = kE / (2 * (1 + kNu));
  want.push_back({rod(std::sqrt(G * s.torsion_constant / (kRho * (s.i1 + s.i2))), 1), 5e-4});
  std::sort(want.begin(), want.end());
  // Bending planes, torsion and axial interleave: take each expected frequency's nearest.
  for (const auto& [w, tol] : want) {
    const auto nearest = std::min_element(got.begin(), got.end(), [&](double a, double b) {
      return std::abs(a - w) < std::abs(b - w);
    });
    EXPECT_NEAR(*nearest, w, tol * w) << "expected " << w << " rad/s";
  }
  EXPECT_NEAR(got[0], bending(s.i2, 0), 1e-7 * got[0]);  // the softer plane first
}

TEST(FrameBeam, TheSameCantileverInAnyOrientationHasTheSameFrequencies) {
  BeamSection s = bar_section();
  s.shear_factor1 = s.shear_factor2 = 5.0 / 6;  // Timoshenko: shear enters the transformation
  BeamMassOptions timoshenko;                   // consistent, rotary inertia, shear in mass
  const std::vector<double> along_x =
      frequencies(cantilever({1, 0, 0}, {0, 1, 0}, s, timoshenko), 10);
  // Plane 1 must turn with the beam: each v is the x case's y axis carried by the same rotation.
  const Vector3 skew = Vector3(1, 2, 3).normalized();
  const Eigen::Matrix3d to_skew =
      Eigen::Quaterniond::FromTwoVectors(Vector3::UnitX(), skew).toRotationMatrix();
  const struct {
    Vector3 axis, v;
  } cases[] = {{{0, 1, 0}, {0, 0, 1}},
               {{0, 0, 1}, {1, 0, 0}},
               {{0, 0, 1}, {-1, 1, 0}},
               {skew, to_skew * Vector3::UnitY()}};
  for (const auto& c : cases) {
    const std::vector<double> got = frequencies(cantilever(c.axis, c.v, s, timoshenko), 10);
    ASSERT_EQ(got.size(), along_x.size());
    // Only round-off of the rotations and the eigensolver's convergence (1.2e-9 measured on
    // the 10th mode) separate them: 1e-8.
    for (std::size_t i = 0; i < got.size(); ++i)
      EXPECT_NEAR(got[i], along_x[i], 1e-8 * along_x[i])
          << "mode " << i + 1 << " along (" << c.axis.transpose() << ")";
  }
}

TEST(FrameBeam, ShearFlexibilityLowersBendingAsTimoshenkoSays) {
  // A deep bar (depth/length 0.2): the first bending mode with shear and rotary inertia against
  // Euler–Bernoulli's. Timoshenko's correction for the cantilever's first mode is about
  // 1 − (1 + E/(κG)) (βL)² r²/(2 L²)·… ; here only the sign and size: 1-3 % lower.
  BeamSection deep = bar_section();
  deep.area = 0.2 * 0.2;
  deep.i1 = deep.i2 = std::pow(0.2, 4) / 12;
  deep.torsion_constant = 2 * deep.i1;
  BeamSection timo = deep;
  timo.shear_factor1 = timo.shear_factor2 = 5.0 / 6;
  const double eb = frequencies(cantilever({1, 0, 0}, {0, 1, 0}, deep), 2)[0];
  const double t = frequencies(cantilever({1, 0, 0}, {0, 1, 0}, timo, {}), 2)[0];
  EXPECT_LT(t, eb * 0.995);
  EXPECT_GT(t, eb * 0.95);
}

TEST(FrameBeam, TipLoadDeflectionsAreTheCantileverFormulas) {
  // Static: a tip force F along the skew axis' plane-2 direction gives F L³/(3 E I2), and a tip
  // torque T gives T L/(G J), whatever the orientation.
  const BeamSection s = bar_section();
  const Vector3 axis = Vector3(1, -1, 2).normalized();
  const Vector3 v = axis.cross(Vector3::UnitZ()).normalized();
  const RotorModel model = cantilever(axis, v, s);
  const auto beam = std::dynamic_pointer_cast<const FrameBeam>(model.elements().front());
  const Vector3 plane2 = beam->local_axes().row(2);
  const LinearRotorSystem system = build_linear_system(model);
  Vector f = Vector::Zero(system.size());
  const Index tip = kElements * kDofsPerNode;
  const double F = 100.0, T = 10.0;
  f.segment<3>(tip) = F * plane2;
  f.segment<3>(tip + 3) = T * axis;
  const Vector q = static_deflection(model, system, f);
  const double G = kE / (2 * (1 + kNu));
  EXPECT_NEAR(q.segment<3>(tip).dot(plane2), F * std::pow(kLength, 3) / (3 * kE * s.i2),
              1e-9 * F * std::pow(kLength, 3) / (3 * kE * s.i2));
  EXPECT_NEAR(q.segment<3>(tip + 3).dot(axis), T * kLength / (G * s.torsion_constant),
              1e-9 * T * kLength / (G * s.torsion_constant));
  EXPECT_EQ(q.head<6>().norm(), 0.0) << "the clamp is eliminated exactly";
}

TEST(FrameBeam, OffsetEndsCarryTheLoadThroughRigidArms) {
  // A cantilever along x whose ends sit e above its nodes (offsets (0, 0, e), a clamp at node
  // a). An axial force F at node b reaches the beam's end as F and the moment −w × F =
  // (0, −eF, 0): u_x = FL/(EA) + e²FL/(EI2), u_z = eFL²/(2EI2), θ_y = −eFL/(EI2) at the node.
  const BeamSection s = bar_section();
  const double e = 0.05, F = 1000.0;
  BeamOffsets offsets;
  offsets.a = offsets.b = Vector3(0, 0, e);
  std::vector<Node> nodes = {{1, 0.0, 0.0, 0.0}, {2, 0.0, kLength, 0.0}};
  const auto beam =
      std::make_shared<FrameBeam>(0, 1, Vector3::Zero(), Vector3(kLength, 0, 0), Vector3(0, 1, 0),
                                  s, steel(), euler_bernoulli_mass(), offsets);
  EXPECT_DOUBLE_EQ(beam->length(), kLength);
  const RotorModel model("offset", UnitSystem::SI, nodes, {beam}, NoDamping{}, {},
                         {0, 1, 2, 3, 4, 5});
  const LinearRotorSystem system = build_linear_system(model);
  Vector f = Vector::Zero(system.size());
  f[6] = F;
  const Vector q = static_deflection(model, system, f);
  const double EA = kE * s.area, EI = kE * s.i2, L = kLength;
  EXPECT_NEAR(q[6], F * L / EA + e * e * F * L / EI, 1e-9 * q[6]);
  EXPECT_NEAR(q[8], e * F * L * L / (2 * EI), 1e-9 * q[8]);
  EXPECT_NEAR(q[10], -e * F * L / EI, 1e-9 * std::abs(q[10]));
  EXPECT_NEAR(q[7], 0.0, 1e-12 * q[6]);
}

TEST(NodeMass, AnOffsetMassIsARigidBodyAboutTheNode) {
  // m at offset c: its inertia about the node is J + m(|c|² I − c cᵀ), and a rotation θ moves
  // the centre by θ × c.
  const Eigen::Vector3d c(0.1, -0.2, 0.3);
  Eigen::Matrix3d J = Eigen::Matrix3d::Zero();
  J.diagonal() << 1.0, 2.0, 3.0;
  const Matrix6 M = rigid_body_mass(5.0, J, c);
  const Eigen::Vector3d theta(0.01, 0.02, -0.03);
  Eigen::Matrix<double, 6, 1> q;
  q << 0, 0, 0, theta;
  // Kinetic energy of a rotation rate θ about the node: ½ θᵀ J θ + ½ m |θ × c|².
  const double energy = 0.5 * q.dot(M * q);
  const double want = 0.5 * theta.dot(J * theta) + 0.5 * 5.0 * theta.cross(c).squaredNorm();
  EXPECT_NEAR(energy, want, 1e-15);
  EXPECT_NO_THROW(NodeMass(0, M));
  Matrix6 bad = M;
  bad(3, 4) = bad(4, 3) = 100.0;  // products of inertia no body has
  EXPECT_THROW(NodeMass(0, bad), ModelError);
}

TEST(ScalarSpring, SpringsBetweenTwoDofsOfOneNodeOrTwo) {
  const ScalarSpring ground({0, Dof::Uy}, std::nullopt, 3.0, 0.5);
  EXPECT_EQ(ground.nodes().size(), 1u);
  EXPECT_EQ(ground.stiffness()(1, 1), 3.0);
  EXPECT_EQ(ground.damping()(1, 1), 0.5);
  const ScalarSpring same({0, Dof::Ux}, ScalarDof{0, Dof::Rz}, 2.0, 0.0);
  EXPECT_EQ(same.stiffness()(0, 5), -2.0);
  EXPECT_EQ(same.stiffness()(5, 5), 2.0);
  const ScalarSpring two({0, Dof::Uz}, ScalarDof{1, Dof::Ux}, 4.0, 0.0);
  EXPECT_EQ(two.stiffness()(2, 6), -4.0);
  EXPECT_EQ(two.stiffness()(6, 6), 4.0);
  EXPECT_THROW(ScalarSpring({0, Dof::Ux}, ScalarDof{0, Dof::Ux}, 1.0, 0.0), ModelError);
}

}  // namespace
}  // namespace rubdyn
