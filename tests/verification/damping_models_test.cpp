// Damping models of theory.md §3 on a free–free steel beam (no supports, so K is all shaft
// stiffness and every model is exactly proportional): the damping ratio of each elastic mode has a
// closed form. The eigen-solve resolves ζ to ~1e-9, so 1e-7 absolute is asked.
#include <gtest/gtest.h>

#include <cmath>
#include <set>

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

// Damping of a shaft's own (`[[shaft]] damping`, theory.md §3.5). On every element of the beam it
// is the model's damping exactly; on some elements it damps each mode by the share of its strain
// energy (β) those elements hold.
RotorModel beam_with_element_damping(ShaftDamping damping, int damped_elements = 1 << 30) {
  test::UniformBeam b;
  b.ends = test::BeamEnds::FreeFree;
  b.elements = 20;
  b.element_damping = damping;
  b.damped_elements = damped_elements;
  return test::uniform_beam(b);  // [damping] none
}

// The matrices compared below are the same element matrices summed in another order: they
// agree to round-off, so 1e-14 relative is asked.
double relative_difference(const SparseMatrix& a, const SparseMatrix& b) {
  return (Matrix(a) - Matrix(b)).norm() / Matrix(b).norm();
}

TEST(ElementDamping, RayleighOnEveryShaftIsTheModelsRayleigh) {
  const LinearRotorSystem own = build_linear_system(beam_with_element_damping({2.0, 1e-5, 0.0}));
  const LinearRotorSystem model = build_linear_system(beam_with(RayleighDamping{2.0, 1e-5}));
  EXPECT_LT(relative_difference(own.damping, model.damping), 1e-14);
  EXPECT_FALSE(own.damping_reference_frequency.has_value());
}

TEST(ElementDamping, ALossFactorOnEveryShaftIsTheModelsStructuralDamping) {
  const LinearRotorSystem own = build_linear_system(beam_with_element_damping({0, 0, 0.04}));
  const LinearRotorSystem model = build_linear_system(beam_with(StructuralDamping{0.04, {}}));
  ASSERT_TRUE(own.damping_reference_frequency && model.damping_reference_frequency);
  EXPECT_EQ(*own.damping_reference_frequency, *model.damping_reference_frequency);
  EXPECT_LT(relative_difference(own.damping, model.damping), 1e-14);
  // Both together add: the model's g and the elements' g_e on the same K.
  const RotorModel both =
      RotorModel("both", beam_with(NoDamping{}).units(), beam_with(NoDamping{}).nodes(),
                 beam_with_element_damping({0, 0, 0.04}).elements(), StructuralDamping{0.01, {}});
  const LinearRotorSystem sum = build_linear_system(both);
  EXPECT_LT(relative_difference(sum.damping, 1.25 * model.damping), 1e-14);
}

TEST(ElementDamping, BetaOnPartOfTheShaftDampsEachModeByItsStrainEnergyThere) {
  // First-order perturbation of the undamped modes φ: ζ = (β ω / 2) φᵀ K_d φ / φᵀ K φ, with K_d
  // the damped elements' stiffness. The neglected terms are O(ζ) relative, ζ ≤ 1e-3 here: 1 %.
  const double beta = 1e-6;
  // The first 6 of 20 elements: each mode holds another share of its strain energy there.
  const RotorModel half = beam_with_element_damping({0.0, beta, 0.0}, 6);
  const LinearRotorSystem sys = build_linear_system(half);
  const Matrix k = Matrix(sys.stiffness), kd = Matrix(sys.damping) / beta;
  const std::vector<Mode> undamped = elastic_modes(beam_with(NoDamping{}), 8);
  const std::vector<Mode> damped = elastic_modes(half, 8);
  ASSERT_EQ(undamped.size(), damped.size());
  int checked = 0;
  std::set<double> shares;
  for (std::size_t i = 0; i < damped.size(); ++i) {
    const Mode& m = undamped[i];
    if (m.kind != ModeKind::Lateral) continue;
    Index peak = 0;
    m.shape.cwiseAbs().maxCoeff(&peak);
    const Vector phi = (m.shape * std::polar(1.0, -std::arg(m.shape[peak]))).real();
    const double share = phi.dot(kd * phi) / phi.dot(k * phi);
    const double expected = beta * m.natural_frequency / 2 * share;
    EXPECT_NEAR(damped[i].damping_ratio, expected, 1e-2 * expected) << i << " share " << share;
    EXPECT_GT(share, 0.01);  // the damped end holds part of each mode's strain energy,
    EXPECT_LT(share, 0.5);   // less than the other 14 elements
    shares.insert(std::round(share * 1000));
    ++checked;
  }
  EXPECT_GE(checked, 4);
  EXPECT_GE(shares.size(), 2u);  // not one ratio for all: the share differs from mode to mode
}

}  // namespace
}  // namespace rubdyn
