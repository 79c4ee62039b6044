// The two eigen-solvers of ModalSolver agree: dense QZ on the whole state space and shift-invert
// Arnoldi (Spectra) for the lowest modes, which the automatic method picks for every block above
// 24 DOFs with sparse damping. Models: a free-free beam (rigid-body modes, K singular) under the
// damping models, and the overhung reference rotor refined (gyroscopic, speed-dependent), and
// the fallback where the sparse solve fails. Arnoldi stops at a relative
// residual of 1e-8 on the shift-inverted operator; the eigenvalue error is first order in it,
// scaled by the operator's non-normality, so 1e-6 relative on λ (a damping ratio of 0.02 to
// 1e-8 absolute, a frequency to 1e-6 relative) is asked; the dense solve is the reference.
#include <gtest/gtest.h>

#include "rubdyn/analysis/modal_analysis.hpp"
#include "rubdyn/core/error.hpp"
#include "rubdyn/core/units.hpp"
#include "rubdyn/elements/rigid_disk.hpp"
#include "rubdyn/elements/spring_damper.hpp"
#include "rubdyn/elements/timoshenko_shaft.hpp"
#include "rubdyn/validation/reference_models.hpp"
#include "support/test_models.hpp"

namespace rubdyn {
namespace {

constexpr double kRelativeTolerance = 1e-6;

ModalResult solve_with(const RotorModel& model, ModalOptions::Method method, double speed) {
  ModalOptions options;
  options.count = 12;
  options.method = method;
  return ModalSolver(build_linear_system(model), options).solve(speed);
}

// Largest |λ_sparse − λ_dense| / |λ_dense| over the elastic modes both report; both must report
// the same number of rigid-body modes (one per rigid-body motion) and the same kinds.
double worst_disagreement(const RotorModel& model, double speed) {
  const auto split = [&](ModalOptions::Method method, int& rigid) {
    std::vector<Mode> elastic;
    rigid = 0;
    for (Mode& m : solve_with(model, method, speed).modes) {
      if (m.rigid_body)
        ++rigid;
      else
        elastic.push_back(std::move(m));
    }
    return elastic;
  };
  int rigid_dense = 0, rigid_sparse = 0;
  const std::vector<Mode> dense = split(ModalOptions::Method::Dense, rigid_dense);
  const std::vector<Mode> sparse = split(ModalOptions::Method::Sparse, rigid_sparse);
  EXPECT_EQ(rigid_dense, rigid_sparse);
  EXPECT_EQ(dense.size(), sparse.size());
  double worst = 0;
  for (std::size_t i = 0; i < std::min(dense.size(), sparse.size()); ++i) {
    EXPECT_EQ(dense[i].kind, sparse[i].kind) << "mode " << i;
    worst = std::max(worst, std::abs(sparse[i].eigenvalue - dense[i].eigenvalue) /
                                std::abs(dense[i].eigenvalue));
  }
  return worst;
}

// The automatic method's modes are those of the path it should have picked, bit for bit.
void expect_same_modes(const ModalResult& a, const ModalResult& b) {
  ASSERT_EQ(a.modes.size(), b.modes.size());
  for (std::size_t i = 0; i < a.modes.size(); ++i)
    EXPECT_EQ(a.modes[i].eigenvalue, b.modes[i].eigenvalue) << "mode " << i;
}

RotorModel free_beam(DampingSpec damping) {
  test::UniformBeam b;
  b.ends = test::BeamEnds::FreeFree;
  b.elements = 20;  // 84-DOF lateral block
  const RotorModel bare = test::uniform_beam(b);
  return RotorModel("free beam", bare.units(), bare.nodes(), bare.elements(), damping);
}

TEST(EigenMethods, AgreeOnAFreeBeamUnderSparseDampingModels) {
  for (const DampingSpec& damping :
       {DampingSpec{NoDamping{}}, DampingSpec{StructuralDamping{0.05, std::nullopt}},
        DampingSpec{RayleighDamping{0.0, 2e-5}}}) {  // αM would damp the rigid-body motions
    EXPECT_LT(worst_disagreement(free_beam(damping), 0.0), kRelativeTolerance)
        << "damping model " << damping.index();
  }
}

TEST(EigenMethods, ModalDampingIsSolvedDensely) {
  // Its C couples every DOF: no sparsity for Arnoldi to use, and ~1e-6 accuracy when forced.
  const RotorModel model = free_beam(ModalDamping{0.02});
  ModalOptions automatic;
  automatic.count = 12;
  const ModalResult a = ModalSolver(build_linear_system(model), automatic).solve(0.0);
  const ModalResult d = solve_with(model, ModalOptions::Method::Dense, 0.0);
  expect_same_modes(a, d);
}

TEST(EigenMethods, AgreeOnASpinningOverhungRotor) {
  const RotorModel model =
      validation::refined_reference_rotor(40);  // 164-DOF lateral block, gyroscopic
  for (double rpm : {0.0, 3000.0, 30000.0})
    EXPECT_LT(worst_disagreement(model, rpm_to_rad_s(rpm)), kRelativeTolerance) << rpm << " rpm";
}

TEST(EigenMethods, AutomaticPicksSparseAboveTheCrossover) {
  // The automatic choice gives the sparse solver's modes for a large block, bit for bit.
  const RotorModel model = validation::refined_reference_rotor(40);
  ModalOptions automatic;
  automatic.count = 12;
  const ModalResult a = ModalSolver(build_linear_system(model), automatic).solve(1000.0);
  const ModalResult s = solve_with(model, ModalOptions::Method::Sparse, 1000.0);
  expect_same_modes(a, s);
}

TEST(EigenMethods, ABlockTheSparseSolveFailsOnFallsBackToTheDenseSolve) {
  // Rayleigh damping C = 1·M on a free beam puts a root of every rigid-body motion at −1 1/s,
  // the sparse solve's shift: K + σC + σ²M = K is singular there and its LU fails. The
  // automatic method still answers, with the dense solve's modes; Sparse, asked for, reports it.
  const RotorModel model = free_beam(RayleighDamping{1.0, 0.0});
  ModalOptions automatic;
  automatic.count = 12;
  const ModalResult a = ModalSolver(build_linear_system(model), automatic).solve(0.0);
  const ModalResult d = solve_with(model, ModalOptions::Method::Dense, 0.0);
  expect_same_modes(a, d);
  EXPECT_THROW(solve_with(model, ModalOptions::Method::Sparse, 0.0), SolverError);
}

}  // namespace
}  // namespace rubdyn
