// Closed-form beam and rod frequencies
// (tests/data/reference_cases/closed_form_beam_frequencies.json: Euler–Bernoulli cantilever,
// pinned–pinned and free–free; Timoshenko pinned–pinned; axial and torsional rods). Each check
// states its tolerance from the discretisation error it expects.
#include <gtest/gtest.h>

#include <cmath>

#include "rubdyn/analysis/campbell.hpp"
#include "support/reference_case.hpp"
#include "support/test_models.hpp"

namespace rubdyn {
namespace {

std::vector<double> elastic_frequencies(const RotorModel& model, ModeKind kind, Index count) {
  ModalOptions options;
  // Enough modes that `count` distinct ones of `kind` are among them: bending pairs count twice,
  // and a slender shaft has a dozen bending modes below its first axial one.
  options.count = kind == ModeKind::Lateral ? 4 * count + 12 : 60;
  const ModalResult r = ModalSolver(build_linear_system(model), options).solve(0.0);
  std::vector<double> w;
  for (const Mode& m : r.modes) {
    if (m.rigid_body || m.kind != kind) continue;
    // Bending modes come in degenerate x/y pairs at rest: keep one of each pair.
    if (kind == ModeKind::Lateral && !w.empty() &&
        std::abs(m.natural_frequency - w.back()) < 1e-6 * w.back())
      continue;
    w.push_back(m.natural_frequency);
    if (static_cast<Index>(w.size()) == count) break;
  }
  return w;
}

void expect_frequencies(const std::vector<double>& got, const nlohmann::json& want, double rtol) {
  ASSERT_GE(got.size(), want.size());
  for (std::size_t i = 0; i < want.size(); ++i)
    EXPECT_NEAR(got[i], want[i].get<double>(), rtol * want[i].get<double>()) << "mode " << i + 1;
}

class BeamCase : public ::testing::TestWithParam<int> {
 protected:
  nlohmann::json c =
      test::load_reference_case("closed_form_beam_frequencies.json")["cases"][GetParam()];
  test::UniformBeam beam(test::BeamEnds ends, bool shear, int elements = 40) const {
    test::UniformBeam b;
    b.elements = elements;
    b.length = c["L_m"].get<double>();
    b.outer_diameter = c["d_m"].get<double>();
    b.ends = ends;
    if (shear) b.shear_coefficient = c["kappa_Cowper_solid"].get<double>();
    b.rotary_inertia = shear;  // the Euler–Bernoulli closed forms have no rotary inertia
    return b;
  }
};

// Bending: 40 Hermite elements put the 4th mode within ~1e-6 (the JSON's own 200-element check
// reaches 1e-6); the end springs are 1e10 times the beam stiffness, adding ~1e-10. Tolerance 1e-5.
TEST_P(BeamCase, EulerBernoulliCantilever) {
  expect_frequencies(
      elastic_frequencies(test::uniform_beam(beam(test::BeamEnds::Cantilever, false)),
                          ModeKind::Lateral, 4),
      c["EB_cantilever_rad_s"], 1e-5);
}

TEST_P(BeamCase, EulerBernoulliPinnedPinned) {
  expect_frequencies(elastic_frequencies(test::uniform_beam(beam(test::BeamEnds::Pinned, false)),
                                         ModeKind::Lateral, 4),
                     c["EB_pinned_pinned_rad_s"], 1e-5);
}

TEST_P(BeamCase, EulerBernoulliFreeFreeWithRigidBodyModesReported) {
  const RotorModel model = test::uniform_beam(beam(test::BeamEnds::FreeFree, false));
  expect_frequencies(elastic_frequencies(model, ModeKind::Lateral, 3),
                     c["EB_free_free_elastic_rad_s"], 1e-5);
  ModalOptions options;
  options.count = 8;
  const ModalResult r = ModalSolver(build_linear_system(model), options).solve(0.0);
  // Free in space: 2 lateral translations, 2 tilts, axial, torsion — six zero frequencies, each
  // reported (a rigid mode is a double zero eigenvalue of the state form, kept once per mode).
  int rigid = 0;
  for (const Mode& m : r.modes) {
    rigid += m.rigid_body ? 1 : 0;
    EXPECT_TRUE(m.stable);  // rigid-body roots ±ε are neutral, never "unstable"
  }
  EXPECT_GE(rigid, 6);
  // Rigid-body "frequencies" are round-off and must not cross the 1x/rev line near 0 rpm: below
  // the first elastic mode a free beam has no critical speed.
  CampbellOptions campbell;
  for (int k = 0; k <= 10; ++k)
    campbell.speeds.push_back(0.05 * k * c["EB_free_free_elastic_rad_s"][0].get<double>());
  campbell.modes = 8;
  EXPECT_TRUE(campbell_diagram(ModalSolver(build_linear_system(model), options), campbell)
                  .critical_speeds.empty());
}

// Timoshenko pinned–pinned: the shear-deformable element converges like h² (the JSON's own
// 200-element FE shows the same: ≤ 8e-5). Measured at 40 elements: 2e-4 (mode 2) to 1.9e-3
// (mode 4, a wavelength of 2.5 diameters) in the thick case; 160 elements bring that below 1.2e-4.
TEST_P(BeamCase, TimoshenkoPinnedPinned) {
  expect_frequencies(
      elastic_frequencies(test::uniform_beam(beam(test::BeamEnds::Pinned, true, 160)),
                          ModeKind::Lateral, 4),
      c["Timoshenko_pinned_pinned_rad_s"], 2e-4);
}

// Consistent linear rod elements overestimate a mode of wavenumber k by (kh)²/24 + O((kh)⁴), h the
// element length. That leading term is checked to 5 % (the O((kh)⁴) remainder is < 2 % of it here),
// which tests the rod matrices far more sharply than a bare tolerance would.
void expect_rod_error(const std::vector<double>& got, const nlohmann::json& want, double wave_speed,
                      double h) {
  ASSERT_GE(got.size(), want.size());
  for (std::size_t i = 0; i < want.size(); ++i) {
    const double w = want[i].get<double>();
    const double kh = w / wave_speed * h;
    const double predicted = kh * kh / 24;
    EXPECT_NEAR(got[i] / w - 1, predicted, 0.05 * predicted) << "mode " << i + 1;
  }
}

TEST_P(BeamCase, AxialRod) {
  const test::UniformBeam b = beam(test::BeamEnds::FreeFree, false);
  const double c_axial = std::sqrt(b.material.youngs_modulus / b.material.density);
  const double h = b.length / b.elements;
  expect_rod_error(elastic_frequencies(test::uniform_beam(b), ModeKind::Axial, 2),
                   c["axial_free_free_rad_s"], c_axial, h);
  expect_rod_error(elastic_frequencies(test::uniform_beam(beam(test::BeamEnds::Cantilever, false)),
                                       ModeKind::Axial, 2),
                   c["axial_fixed_free_rad_s"], c_axial, h);
}

TEST_P(BeamCase, TorsionalRod) {
  const test::UniformBeam b = beam(test::BeamEnds::FreeFree, false);
  const double c_shear = std::sqrt(b.material.shear_modulus / b.material.density);
  const double h = b.length / b.elements;
  expect_rod_error(elastic_frequencies(test::uniform_beam(b), ModeKind::Torsional, 2),
                   c["torsion_free_free_rad_s"], c_shear, h);
  expect_rod_error(elastic_frequencies(test::uniform_beam(beam(test::BeamEnds::Cantilever, false)),
                                       ModeKind::Torsional, 2),
                   c["torsion_fixed_free_rad_s"], c_shear, h);
}

INSTANTIATE_TEST_SUITE_P(SlenderAndThick, BeamCase, ::testing::Values(0, 1));

}  // namespace
}  // namespace rubdyn
