// Matrix properties every element must have: M and K symmetric, M positive definite on a shaft,
// K positive semidefinite with exactly the rigid-body null space, G skew-symmetric.
#include <gtest/gtest.h>

#include <Eigen/Eigenvalues>

#include "rubdyn/core/error.hpp"
#include "rubdyn/elements/rigid_disk.hpp"
#include "rubdyn/elements/spring_damper.hpp"
#include "rubdyn/elements/timoshenko_shaft.hpp"
#include "rubdyn/model/assembly.hpp"
#include "support/test_models.hpp"

namespace rubdyn {
namespace {

const Material kSteel{"steel", 211e9, 81.2e9, 7810.0};

TimoshenkoShaft hollow_shaft() {
  const ShaftSection s{0.1, 0.06};
  return TimoshenkoShaft(0, 1, 0.2, s, kSteel, cowper_shear_coefficient(s, 0.3));
}

// Round-off tolerance relative to the largest entry: matrices are built from a few products of
// exact fractions, so 1e-13 leaves ~100 ulp of slack.
constexpr double kSymmetry = 1e-13;

TEST(TimoshenkoShaft, MassAndStiffnessAreSymmetric) {
  const TimoshenkoShaft e = hollow_shaft();
  const Matrix m = e.mass(), k = e.stiffness();
  EXPECT_LE((m - m.transpose()).cwiseAbs().maxCoeff(), kSymmetry * m.cwiseAbs().maxCoeff());
  EXPECT_LE((k - k.transpose()).cwiseAbs().maxCoeff(), kSymmetry * k.cwiseAbs().maxCoeff());
}

TEST(TimoshenkoShaft, GyroscopicIsSkewSymmetricAndEqualsKst) {
  const TimoshenkoShaft e = hollow_shaft();
  const Matrix g = e.gyroscopic();
  EXPECT_GT(g.cwiseAbs().maxCoeff(), 0.0);
  EXPECT_LE((g + g.transpose()).cwiseAbs().maxCoeff(), kSymmetry * g.cwiseAbs().maxCoeff());
  EXPECT_EQ((e.spin_acceleration_stiffness() - g).cwiseAbs().maxCoeff(), 0.0);
}

TEST(TimoshenkoShaft, MassIsPositiveDefinite) {
  Eigen::SelfAdjointEigenSolver<Matrix> eig(hollow_shaft().mass());
  EXPECT_GT(eig.eigenvalues().minCoeff(), 0.0);
}

TEST(TimoshenkoShaft, StiffnessHasExactlySixRigidBodyModes) {
  // A free element moves rigidly in 3 translations and 3 rotations; every other mode strains it.
  const Matrix k = hollow_shaft().stiffness();
  Eigen::SelfAdjointEigenSolver<Matrix> eig(k);
  const double scale = eig.eigenvalues().cwiseAbs().maxCoeff();
  int zero = 0;
  for (Index i = 0; i < 12; ++i) {
    EXPECT_GT(eig.eigenvalues()[i], -1e-12 * scale);
    if (std::abs(eig.eigenvalues()[i]) < 1e-10 * scale) ++zero;
  }
  EXPECT_EQ(zero, 6);
}

TEST(TimoshenkoShaft, RigidTiltProducesNoForce) {
  // Rigid rotation θ about y: ux = θ z, ry = θ (dux/dz = ry, theory.md §1); about x: uy = −θ z,
  // rx = θ.
  const TimoshenkoShaft e = hollow_shaft();
  const double L = e.length();
  Vector about_y = Vector::Zero(12), about_x = Vector::Zero(12);
  about_y << 0, 0, 0, 0, 1, 0, L, 0, 0, 0, 1, 0;
  about_x << 0, 0, 0, 1, 0, 0, 0, -L, 0, 1, 0, 0;
  const Matrix k = e.stiffness();
  EXPECT_LE((k * about_y).norm(), 1e-12 * k.norm());
  EXPECT_LE((k * about_x).norm(), 1e-12 * k.norm());
}

TEST(TimoshenkoShaft, TotalMassAndRotaryInertiaAreExact) {
  // Rigid translation picks out the element mass ρAL; a rigid tilt with the section rotation
  // gives ρI L plus the ∫ρA z² dz of the translating slices about node 0.
  const TimoshenkoShaft e = hollow_shaft();
  const double rho = kSteel.density, L = e.length();
  const double A = e.section().area();
  Vector tx = Vector::Zero(12);
  tx[0] = tx[6] = 1;
  EXPECT_NEAR(tx.dot(e.mass() * tx), rho * A * L, 1e-12 * rho * A * L);
  Vector tilt = Vector::Zero(12);
  tilt << 0, 0, 0, 0, 1, 0, L, 0, 0, 0, 1, 0;
  const double want = rho * e.section().second_moment() * L + rho * A * L * L * L / 3;
  EXPECT_NEAR(tilt.dot(e.mass() * tilt), want, 1e-12 * want);
}

TEST(RigidDisk, GyroscopicSignFollowsSpec) {
  // docs/theory.md §2.2: Id r̈x + Ip Ω ṙy = Mx, so G(rx, ry) = +Ip and G(ry, rx) = −Ip.
  const RigidDisk d(0, {2.0, 0.5, 0.3});
  const Matrix g = d.gyroscopic();
  EXPECT_EQ(g(3, 4), 0.5);
  EXPECT_EQ(g(4, 3), -0.5);
  EXPECT_EQ(d.mass()(5, 5), 0.5);
  EXPECT_EQ(d.mass()(3, 3), 0.3);
}

TEST(TimoshenkoShaft, GyroscopicSignMatchesDiskConvention) {
  // A slice behaves like a thin disk: the rx row couples to ṙy with a positive coefficient.
  const Matrix g = hollow_shaft().gyroscopic();
  EXPECT_GT(g(3, 4), 0.0);
  EXPECT_LT(g(4, 3), 0.0);
}

TEST(SpringDamper, NodeToNodeActsOnRelativeMotion) {
  SupportCoefficients c;
  c.stiffness(0, 0) = 3.0;
  c.stiffness(0, 1) = 1.0;  // cross-coupled kxy
  c.damping(1, 1) = 2.0;
  const SpringDamper s(0, 1, c);
  Vector same = Vector::Zero(12);
  same[0] = same[6] = 1.0;
  same[1] = same[7] = -2.0;
  EXPECT_EQ((s.stiffness() * same).norm(), 0.0);
  EXPECT_EQ(s.stiffness()(0, 7), -1.0);
  EXPECT_EQ(s.damping()(7, 7), 2.0);
}

TEST(Assembly, RefusesElementsWithNonFiniteOrHugeEntries) {
  // A model built in code gets the check of the model reader: an element whose matrices
  // overflow is a ModelError naming it, not a NaN mass or a "singular" matrix later.
  test::UniformBeam beam;
  beam.elements = 2;
  beam.material.youngs_modulus = 1e308;
  try {
    assemble(test::uniform_beam(beam));
    ADD_FAILURE() << "no ModelError";
  } catch (const ModelError& e) {
    EXPECT_NE(
        std::string(e.what()).find("matrix of the shaft element at node(s) 0, 1 has an entry of"),
        std::string::npos)
        << e.what();
  }
  SupportCoefficients c;
  c.stiffness(0, 0) = 1e200;
  const RotorModel stiff("stiff", UnitSystem::SI, {{1, 0.0}},
                         {std::make_shared<RigidDisk>(0, DiskProperties{1.0, 1.0, 1.0}),
                          std::make_shared<SpringDamper>(0, c)},
                         NoDamping{});
  EXPECT_THROW(assemble(stiff), ModelError);
  beam.material.youngs_modulus = 211e9;
  EXPECT_NO_THROW(assemble(test::uniform_beam(beam)));
}

}  // namespace
}  // namespace rubdyn
