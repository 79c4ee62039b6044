// Damping models of theory.md §3 on a free–free steel beam (no supports, so K is all shaft
// stiffness and every model is exactly proportional): the damping ratio of each elastic mode has a
// closed form. The eigen-solve resolves ζ to ~1e-9, so 1e-7 absolute is asked.
#include <gtest/gtest.h>

#include "rubdyn/analysis/modal_analysis.hpp"
#include "support/test_models.hpp"

namespace rubdyn {
namespace {

constexpr double kZetaTolerance = 1e-7;

RotorModel beam_with(DampingSpec damping) {
  test::UniformBeam b;
  b.ends = test::BeamEnds::FreeFree;
  b.elements = 20;
  const RotorModel bare = test::uniform_beam(b);
  return RotorModel("damped beam", bare.units(), bare.nodes(), bare.elements(), damping);
}

// The `count` lowest elastic modes (rigid-body modes are not counted); 14 reach ~3900 Hz.
std::vector<Mode> elastic_modes(const RotorModel& model, Index count = 14) {
  ModalOptions options;
  options.count = count;
  std::vector<Mode> out;
  for (Mode& m : ModalSolver(build_linear_system(model), options).solve(0.0).modes)
    if (!m.rigid_body) out.push_back(std::move(m));
  return out;
}

TEST(StructuralDamping, ZetaIsHalfGTimesFrequencyRatio) {
  // C = (g/ω_ref) K ⇒ ζ_i = g ω_i / (2 ω_ref); with ω_ref the first bending frequency, ζ_1 = g/2.
  const double g = 0.05;
  const RotorModel model = beam_with(StructuralDamping{g, std::nullopt});
  const LinearRotorSystem sys = build_linear_system(model);
  ASSERT_TRUE(sys.damping_reference_frequency.has_value());
  const std::vector<Mode> modes = elastic_modes(model);
  ASSERT_FALSE(modes.empty());
  EXPECT_EQ(modes.front().kind, ModeKind::Lateral);
  EXPECT_NEAR(*sys.damping_reference_frequency, modes.front().natural_frequency,
              1e-9 * modes.front().natural_frequency);
  for (const Mode& m : modes)
    EXPECT_NEAR(m.damping_ratio, g * m.natural_frequency / (2 * *sys.damping_reference_frequency),
                kZetaTolerance);
}

TEST(StructuralDamping, GivenReferenceFrequencyIsUsed) {
  const double g = 0.03, wref = 2000.0;
  const std::vector<Mode> modes = elastic_modes(beam_with(StructuralDamping{g, wref}));
  for (const Mode& m : modes)
    EXPECT_NEAR(m.damping_ratio, g * m.natural_frequency / (2 * wref), kZetaTolerance);
}

TEST(ModalDamping, EveryElasticModeGetsTheGivenRatio) {
  const std::vector<Mode> modes = elastic_modes(beam_with(ModalDamping{0.02}));
  ASSERT_GE(modes.size(), 5u);
  for (const Mode& m : modes) EXPECT_NEAR(m.damping_ratio, 0.02, kZetaTolerance);
}

TEST(RayleighDamping, ZetaFollowsAlphaOverTwoOmegaPlusBetaOmegaOverTwo) {
  const double alpha = 2.0, beta = 1e-5;
  // The 8 lowest (to ~2000 Hz): above them the dense solve's ζ under βK is good to ~1e-6 only.
  const std::vector<Mode> modes = elastic_modes(beam_with(RayleighDamping{alpha, beta}), 8);
  int checked = 0;
  for (const Mode& m : modes) {
    if (m.overdamped) continue;  // ζ > 1 (high modes under βK): a pair of real roots
    ++checked;
    const double w = m.natural_frequency;  // |λ| is the undamped ω for proportional damping
    EXPECT_NEAR(m.damping_ratio, alpha / (2 * w) + beta * w / 2, kZetaTolerance);
  }
  EXPECT_GE(checked, 5);
}

TEST(DampedModes, LogDecrementMatchesDampingRatio) {
  for (const Mode& m : elastic_modes(beam_with(ModalDamping{0.1}))) {
    if (m.overdamped) continue;
    const double z = m.damping_ratio;
    EXPECT_NEAR(m.log_decrement, 2 * std::numbers::pi * z / std::sqrt(1 - z * z), 1e-9);
    EXPECT_NEAR(m.damped_frequency, m.natural_frequency * std::sqrt(1 - z * z),
                1e-9 * m.natural_frequency);
  }
}

}  // namespace
}  // namespace rubdyn
