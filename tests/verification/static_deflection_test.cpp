// Static deflection of a cantilever against the closed forms (Timoshenko beam theory):
// tip load P: δ = PL³/(3EI) + PL/(κGA); own weight q = ρAg: δ = qL⁴/(8EI) + qL²/(2κGA);
// plus the rigid-body motion the clamp springs allow (root force F/k and moment·L/k_r).
// Shear-deformable cubic elements are nodally exact for these loads: tolerance 1e-10 relative
// (round-off in a 10-element solve with springs 1e10 times stiffer than the beam).
#include <gtest/gtest.h>

#include "rubdyn/analysis/static_analysis.hpp"
#include "rubdyn/core/error.hpp"
#include "rubdyn/elements/rigid_disk.hpp"
#include "rubdyn/elements/spring_damper.hpp"
#include "rubdyn/elements/timoshenko_shaft.hpp"
#include "support/test_models.hpp"

namespace rubdyn {
namespace {

test::UniformBeam thick_cantilever() {
  test::UniformBeam b;
  b.length = 1.0;
  b.outer_diameter = 0.2;
  b.inner_diameter = 0.1;
  b.elements = 10;
  b.ends = test::BeamEnds::Cantilever;
  const ShaftSection s{b.outer_diameter, b.inner_diameter};
  b.shear_coefficient = cowper_shear_coefficient(s, b.material.poisson_ratio());
  return b;
}

struct Section {
  double EI, kGA, rhoA;
};

Section section_of(const test::UniformBeam& b) {
  const ShaftSection s{b.outer_diameter, b.inner_diameter};
  return {b.material.youngs_modulus * s.second_moment(),
          *b.shear_coefficient * b.material.shear_modulus * s.area(),
          b.material.density * s.area()};
}

TEST(StaticDeflection, CantileverTipLoadWithShear) {
  const test::UniformBeam b = thick_cantilever();
  const RotorModel model = test::uniform_beam(b);
  const LinearRotorSystem sys = build_linear_system(model);
  const double P = 1e4;
  Vector f = Vector::Zero(sys.size());
  f[global_dof(b.elements, Dof::Uy)] = P;
  const Vector q = static_deflection(model, sys, f);
  const Section s = section_of(b);
  const test::EndSprings k = test::end_springs(b);
  const double L = b.length;
  const double want =
      P * L * L * L / (3 * s.EI) + P * L / s.kGA + P / k.lateral + P * L * L / k.rotational;
  EXPECT_NEAR(q[global_dof(b.elements, Dof::Uy)], want, 1e-10 * want);
  // Section rotation at the tip: −rx = PL²/(2EI) + the root rotation PL/k_r.
  const double slope = P * L * L / (2 * s.EI) + P * L / k.rotational;
  EXPECT_NEAR(-q[global_dof(b.elements, Dof::Rx)], slope, 1e-10 * slope);
}

TEST(StaticDeflection, CantileverUnderGravity) {
  const test::UniformBeam b = thick_cantilever();
  const RotorModel model = test::uniform_beam(b);
  const LinearRotorSystem sys = build_linear_system(model);
  const double g = 9.80665;
  const Vector q = static_deflection(model, sys, gravity_load(sys, {0, -g, 0}));
  const Section s = section_of(b);
  const double w = s.rhoA * g, L = b.length;
  const test::EndSprings k = test::end_springs(b);
  const double want = w * L * L * L * L / (8 * s.EI) + w * L * L / (2 * s.kGA) + w * L / k.lateral +
                      (w * L * L / 2) * L / k.rotational;
  EXPECT_NEAR(-q[global_dof(b.elements, Dof::Uy)], want, 1e-10 * want);
}

TEST(StaticDeflection, UnrestrainedModelIsAnErrorNamingTheDof) {
  test::UniformBeam b = thick_cantilever();
  b.ends = test::BeamEnds::FreeFree;
  const RotorModel model = test::uniform_beam(b);
  const LinearRotorSystem sys = build_linear_system(model);
  Vector f = Vector::Zero(sys.size());
  f[1] = 1.0;
  try {
    static_deflection(model, sys, f);
    FAIL() << "expected a ModelError";
  } catch (const ModelError& e) {
    EXPECT_NE(std::string(e.what()).find("not restrained"), std::string::npos) << e.what();
    EXPECT_NE(std::string(e.what()).find("node"), std::string::npos) << e.what();
  }
}

}  // namespace
}  // namespace rubdyn

namespace rubdyn {
namespace {

TEST(StaticDeflection, CrossCoupledSupportIsSolvedAsNonSymmetric) {
  // A rigid disk on a support with kxy = a, kyx = −a (a follower-type cross coupling):
  // [k a; −a k] q = (f, 0) ⇒ qx = f k/(k² + a²), qy = f a/(k² + a²). A symmetric solver would
  // read one triangle and get qy = ∓f a/(k² − a²)·…; exact to round-off here.
  const double k = 1e6, a = 4e5, f = 100.0;
  SupportCoefficients c;
  c.stiffness(0, 0) = c.stiffness(1, 1) = k;
  c.stiffness(0, 1) = a;
  c.stiffness(1, 0) = -a;
  for (int i = 2; i < 6; ++i) c.stiffness(i, i) = k;
  std::vector<std::shared_ptr<const Element>> e = {
      std::make_shared<RigidDisk>(0, DiskProperties{1.0, 0.1, 0.05}),
      std::make_shared<SpringDamper>(0, c)};
  const RotorModel model("cross-coupled", UnitSystem::SI, {{1, 0.0}}, e, NoDamping{});
  const LinearRotorSystem sys = build_linear_system(model);
  Vector load = Vector::Zero(6);
  load[0] = f;
  const Vector q = static_deflection(model, sys, load);
  EXPECT_NEAR(q[0], f * k / (k * k + a * a), 1e-12);
  EXPECT_NEAR(q[1], f * a / (k * k + a * a), 1e-12);
}

}  // namespace
}  // namespace rubdyn
