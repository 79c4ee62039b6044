// Section forces along a shaft against statics (theory.md §4.6). A cantilever and a pinned shaft
// are statically determinate: their shear and bending moment follow from equilibrium alone, so
// the element end forces f_e = K_e q_e − F_e must give them exactly at every node, whatever the
// element's accuracy. Tolerance 1e-9 of the largest value: round-off of a 10-element solve whose
// end springs are 1e10 times stiffer than the beam. A free end carries no section force, in
// statics or in a harmonic response with spin, damping and inertia: the dynamic terms are
// checked there.
#include <gtest/gtest.h>

#include <cmath>

#include "rubdyn/analysis/section_forces.hpp"
#include "rubdyn/analysis/static_analysis.hpp"
#include "rubdyn/analysis/unbalance_response.hpp"
#include "rubdyn/core/error.hpp"
#include "rubdyn/elements/timoshenko_shaft.hpp"
#include "support/test_models.hpp"

namespace rubdyn {
namespace {

test::UniformBeam beam(test::BeamEnds ends) {
  test::UniformBeam b;
  b.length = 1.2;
  b.outer_diameter = 0.08;
  b.inner_diameter = 0.03;
  b.elements = 10;
  b.ends = ends;
  b.shear_coefficient = cowper_shear_coefficient({b.outer_diameter, b.inner_diameter}, 0.3);
  return b;
}

double z_of(const RotorModel& m, Index node) { return m.nodes()[static_cast<std::size_t>(node)].z; }

TEST(SectionForces, CantileverTipLoadGivesConstantShearAndALinearMoment) {
  const test::UniformBeam b = beam(test::BeamEnds::Cantilever);
  const RotorModel model = test::uniform_beam(b);
  const LinearRotorSystem sys = build_linear_system(model);
  const double P = 2500.0, L = b.length;
  Vector f = Vector::Zero(sys.size());
  f[global_dof(b.elements, Dof::Uy)] = P;
  const Vector q = static_deflection(model, sys, f);
  const auto sections = static_section_forces(model, q, Eigen::Vector3d::Zero());
  ASSERT_EQ(sections.size(), static_cast<std::size_t>(b.elements));
  const double tol = 1e-9 * P * L;
  for (const auto& s : sections) {
    for (const auto& [node, r] : {std::pair{s.start, s.at_start}, std::pair{s.end, s.at_end}}) {
      const double z = z_of(model, node);
      EXPECT_NEAR(r[1], P, 1e-9 * P);        // shear y
      EXPECT_NEAR(r[3], -P * (L - z), tol);  // bending moment about x
      for (int c : {0, 2, 4, 5}) EXPECT_NEAR(r[c], 0.0, tol) << c;
    }
  }
  // The tip end carries the load, the section next to the clamp the whole moment.
  EXPECT_NEAR(sections.back().at_end[3], 0.0, tol);
  EXPECT_NEAR(sections.front().at_start[3], -P * L, tol);
}

TEST(SectionForces, PinnedShaftUnderItsOwnWeightGivesTheParabolicMoment) {
  const test::UniformBeam b = beam(test::BeamEnds::Pinned);
  const RotorModel model = test::uniform_beam(b);
  const LinearRotorSystem sys = build_linear_system(model);
  const double g = 9.80665, L = b.length;
  const Eigen::Vector3d gravity(0.0, -g, 0.0);
  const Vector q = static_deflection(model, sys, gravity_load(sys, gravity));
  const ShaftSection section{b.outer_diameter, b.inner_diameter};
  const double w = b.material.density * section.area() * g;  // weight per length
  const auto sections = static_section_forces(model, q, gravity);
  const double tol = 1e-9 * w * L * L / 8;
  for (const auto& s : sections) {
    for (const auto& [node, r] : {std::pair{s.start, s.at_start}, std::pair{s.end, s.at_end}}) {
      const double z = z_of(model, node);
      EXPECT_NEAR(r[1], w * (z - L / 2), 1e-9 * w * L);
      EXPECT_NEAR(r[3], -w * z * (L - z) / 2, tol);
    }
  }
  // The largest moment, wL²/8, at midspan (node 5 of 10).
  EXPECT_NEAR(sections[4].at_end[3], -w * L * L / 8, tol);
}

TEST(SectionForces, AFreeEndCarriesNothingInAHarmonicResponseWithSpinAndDamping) {
  test::UniformBeam b = beam(test::BeamEnds::FreeFree);
  const RotorModel undamped = test::uniform_beam(b);
  const RotorModel model = undamped.with_damping(RayleighDamping{3.0, 2e-5});
  const LinearRotorSystem sys = build_linear_system(model);
  const double F = 100.0, w = 2 * 3.14159 * 150.0, spin = 900.0;  // off every resonance
  const FrequencyResponse r = frequency_response(sys, spin, {{global_dof(0, Dof::Ux), F}}, {w});
  const auto result = harmonic_section_forces(model, sys, r.amplitudes[0], w, spin);
  EXPECT_FALSE(result.modal_damping_left_out);
  const auto& first = result.elements.front();
  const auto& last = result.elements.back();
  // S = −F at the forced end (the node balances the force), 0 at the free end, each to 1e-9 F.
  EXPECT_NEAR(std::abs(first.at_start[0] + F), 0.0, 1e-9 * F);
  for (int c = 1; c < 6; ++c) EXPECT_LT(std::abs(first.at_start[c]), 1e-9 * F * b.length) << c;
  for (int c = 0; c < 6; ++c) EXPECT_LT(std::abs(last.at_end[c]), 1e-9 * F * b.length) << c;
  // In between the shaft carries load, and spin couples the planes: the y shear is not zero.
  EXPECT_GT(std::abs(result.elements[4].at_end[0]), 1e-3 * F);
  EXPECT_GT(std::abs(result.elements[4].at_end[1]), 1e-6 * F);
  // Without the inertia and damping terms the free end would carry load: they matter here.
  const auto at_rest = harmonic_section_forces(model, sys, r.amplitudes[0], 0.0, 0.0);
  EXPECT_GT(std::abs(at_rest.elements.back().at_end[0]), 1e-2 * F);
}

TEST(SectionForces, ModalDampingIsSaidToBeLeftOutAndSizesAreChecked) {
  const RotorModel model =
      test::uniform_beam(beam(test::BeamEnds::Pinned)).with_damping(ModalDamping{0.02});
  const LinearRotorSystem sys = build_linear_system(model);
  const ComplexVector zero = ComplexVector::Zero(sys.size());
  EXPECT_TRUE(harmonic_section_forces(model, sys, zero, 10.0, 0.0).modal_damping_left_out);
  EXPECT_THROW(harmonic_section_forces(model, sys, ComplexVector::Zero(3), 10.0, 0.0), ModelError);
  EXPECT_THROW(static_section_forces(model, Vector::Zero(3), Eigen::Vector3d::Zero()), ModelError);
}

}  // namespace
}  // namespace rubdyn
