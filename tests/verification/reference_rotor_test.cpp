// The reference rotor of theory.md §8.1 (examples/reference_rotor/rotor.toml): its first forward
// critical speed must be close to the paper's 3000 rpm (Fig. 4), below the Euler–Bernoulli hand
// estimate of ~3070 rpm (shear and rotary inertia soften it), and converge under mesh refinement.
// The Fig. 4 claim is the validation library's (rubdyn/validation/reference_rotor.hpp).
#include <fmt/format.h>
#include <gtest/gtest.h>

#include <cmath>

#include "rubdyn/io/model_reader.hpp"
#include "rubdyn/validation/reference_rotor.hpp"
#include "support/validation_inputs.hpp"

namespace rubdyn {
namespace {

// The example's data with the shaft split into `elements` equal elements.
std::string reference_rotor_toml(int elements) {
  std::string s = R"(
[units]
system = "in-lbf-s"
[[material]]
name = "steel"
E = 30.0e6
nu = 0.3
rho_lbm_per_in3 = 0.283
[damping]
model = "none"
[[disk]]
node = 1
mass = 0.4
polar_inertia = 16.0
diametral_inertia = 8.0
)";
  std::string ids;
  for (int i = 0; i <= elements; ++i) {
    s += fmt::format("[[node]]\nid = {}\nz = {}\n", i + 1, 40.0 * (elements - i) / elements);
    ids += fmt::format("{}{}", i ? ", " : "", elements + 1 - i);
  }
  s += fmt::format(
      "[[shaft]]\nnodes = [{}]\nmaterial = \"steel\"\nouter_diameter = 6.0\ninner_diameter = 5.0\n"
      "[[support]]\nnode = {}\nkxx = 1e10\nkyy = 1e10\nkzz = 1e10\nkrx = 1e12\nkry = 1e12\n"
      "krz = 1e12\n",
      ids, elements + 1);
  return s;
}

using validation::Criticals;

Criticals first_criticals(const RotorModel& model, double lo = 0, double hi = 6000, int n = 21) {
  return validation::first_critical_speeds(model, lo, hi, n);
}

TEST(ReferenceRotor, FirstForwardCriticalNear3000rpm) {
  const validation::Fig4Measurement m = validation::measure_fig4(test::validation_inputs());
  const Criticals& c = m.criticals;
  RecordProperty("first_forward_critical_rpm", fmt::format("{:.2f}", c.forward_rpm));
  RecordProperty("first_backward_critical_rpm", fmt::format("{:.2f}", c.backward_rpm));
  // "Close to 3000 rpm" (docs/theory.md §8.1): the stand-in was sized to within a few per cent.
  EXPECT_NEAR(c.forward_rpm, 3000.0, 0.03 * 3000.0);
  EXPECT_LT(c.forward_rpm, 3070.0);  // below the EB estimate: shear and rotary inertia soften
  // Gyroscopic stiffening: the backward critical lies below the forward one.
  EXPECT_LT(c.backward_rpm, c.forward_rpm);
  const auto claims = validation::fig4_claims(m);
  ASSERT_EQ(claims.size(), 1u);
  EXPECT_TRUE(claims[0].passed);
  EXPECT_EQ(claims[0].status, validation::ClaimStatus::Reproduced);
}

TEST(ReferenceRotor, FirstCriticalConvergesUnderMeshRefinement) {
  // Measured: the shear-deformable element with consistent rotary inertia converges like h² here
  // (successive differences 5→10→20→40 elements shrink by ≈ 4), with a tiny constant: the
  // paper's 5 elements sit within 1e-5 of the 40-element value. (The Euler–Bernoulli element,
  // shear = "none", is converged to 1e-7 already at 5 elements: 3069.34 rpm, the hand estimate
  // of theory.md §8.1.)
  std::vector<double> f;
  for (int n : {5, 10, 20, 40})
    f.push_back(
        first_criticals(read_model_string(reference_rotor_toml(n), "generated"), 2800, 3200, 3)
            .forward_rpm);
  const double d1 = std::abs(f[1] - f[0]), d2 = std::abs(f[2] - f[1]), d3 = std::abs(f[3] - f[2]);
  // Observed order log2(d_k / d_k+1) ≥ 1.8 (2 expected; 0.2 for the round-off in d3 ≈ 6e-4 rpm).
  EXPECT_GT(std::log2(d1 / d2), 1.8) << f[0] << " " << f[1] << " " << f[2];
  EXPECT_GT(std::log2(d2 / d3), 1.8) << f[1] << " " << f[2] << " " << f[3];
  EXPECT_NEAR(f[0], f[3], 1e-5 * f[3]);
}

TEST(ReferenceRotor, GeneratedFiveElementModelEqualsTheExample) {
  const Criticals a = first_criticals(
      read_model_file(std::string(RUBDYN_EXAMPLES_DIR) + "/reference_rotor/rotor.toml"));
  const Criticals b = first_criticals(read_model_string(reference_rotor_toml(5), "generated"));
  EXPECT_NEAR(a.forward_rpm, b.forward_rpm, 1e-9 * a.forward_rpm);
}

}  // namespace
}  // namespace rubdyn
