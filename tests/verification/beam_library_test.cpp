// MSC beam-library sections (PBARL, PBEAML) against closed forms: the hollow circle's shear
// factor at Cowper's published limits, the rectangle's torsion constant against
// Saint-Venant's series, and a PBARL BAR cantilever bending in each plane as Timoshenko's
// cantilever does (which pins DIM2 to the element's y and DIM1 to its z).
#include <gtest/gtest.h>

#include <fmt/format.h>
#include <cmath>
#include <numbers>
#include <string>
#include <vector>

#include <Eigen/Dense>

#include "io/detail/beam_library.hpp"
#include "rubdyn/io/nastran_import.hpp"
#include "rubdyn/model/assembly.hpp"

namespace rubdyn {
namespace {

constexpr double kPi = std::numbers::pi;

// Cowper (1966, "The shear coefficient in Timoshenko's beam theory", J. Appl. Mech. 33) gives
// the solid circle 6(1+ν)/(7+6ν) and the thin-walled tube 2(1+ν)/(4+3ν): the hollow circle's
// formula must reach both ends. 1e-7: the radii ratios are 1e-5 away from the ends, and k
// moves by O(m²) at m → 0 and O(1 − m) at m → 1.
TEST(BeamLibrary, AHollowCirclesShearFactorReachesCowpersLimits) {
  for (const double nu : {0.0, 0.3, 0.45}) {
    const double solid = 6 * (1 + nu) / (7 + 6 * nu), thin = 2 * (1 + nu) / (4 + 3 * nu);
    const std::vector<double> nearly_solid = {1.0, 1e-5}, nearly_thin = {1.0, 1.0 - 1e-7};
    EXPECT_NEAR(*bulk::library_section("TUBE", nearly_solid, nu).shear_factor1, solid, 1e-7);
    EXPECT_NEAR(*bulk::library_section("TUBE", nearly_thin, nu).shear_factor2, thin, 1e-6);
  }
  // ROD keeps NASTRAN's 0.9 whatever ν.
  const std::vector<double> rod = {0.02};
  EXPECT_EQ(*bulk::library_section("ROD", rod, 0.3).shear_factor1, 0.9);
}

// Saint-Venant's torsion constant of a b × h rectangle (b ≥ h), from Timoshenko and Goodier's
// Theory of Elasticity: J = (b h³/3) (1 − (192/π⁵)(h/b) Σ_{n odd} tanh(nπb/(2h))/n⁵). Roark's
// fit the library uses is within 0.5 % of it at every aspect ratio (0.49 % at its worst, b/h =
// 1.145; 0.18 % for a square, under 0.01 % beyond b/h = 5).
TEST(BeamLibrary, ARectanglesTorsionConstantIsSaintVenants) {
  for (const double aspect : {1.0, 1.145, 1.5, 2.0, 3.0, 5.0, 10.0, 50.0}) {
    const double h = 0.01, b = aspect * h;
    double series = 0.0;
    for (int n = 1; n < 200; n += 2) series += std::tanh(n * kPi * b / (2 * h)) / std::pow(n, 5);
    const double exact = b * std::pow(h, 3) / 3 * (1 - 192 / std::pow(kPi, 5) * (h / b) * series);
    for (const std::vector<double>& dims : {std::vector<double>{b, h}, std::vector<double>{h, b}})
      EXPECT_NEAR(bulk::library_section("BAR", dims, 0.3).torsion_constant / exact, 1.0, 5e-3)
          << aspect;
  }
}

// One CBAR of a PBARL BAR (width w along z, height h along y, v along y), clamped at grid 1:
// a tip force along y bends it in plane 1, δ = F L³/(3 E I1) + F L/(K G A) with I1 = w h³/12;
// along z in plane 2 with I2 = h w³/12. The element is exact for a tip load, so 1e-10.
TEST(BeamLibrary, ABarCantileverBendsInEachPlaneAsTimoshenkos) {
  const double length = 0.3, w = 0.01, h = 0.04, e = 2.1e11, nu = 0.3, g = e / (2 * (1 + nu));
  const std::string deck = fmt::format(
      "SOL 101\nCEND\nSPC = 1\nBEGIN BULK\nGRID,1,,0.,0.,0.\nGRID,2,,{:.17g},0.,0.\n"
      "MAT1,20,2.1+11,,.3,7800.\nSPC1,1,123456,1\nCBAR,1,10,1,2,0.,1.,0.\nPBARL,10,20,,BAR\n"
      ",{:.17g},{:.17g}\nENDDATA\n",
      length, w, h);
  const NastranImport imported = import_nastran_string(deck, "bar.bdf", UnitSystem::SI);
  const Matrix k = Matrix(assemble(imported.model).stiffness).bottomRightCorner(6, 6);
  const Eigen::VectorXd flexibility_y = k.ldlt().solve(Eigen::VectorXd::Unit(6, 1));
  const Eigen::VectorXd flexibility_z = k.ldlt().solve(Eigen::VectorXd::Unit(6, 2));
  const double area = w * h, i1 = w * std::pow(h, 3) / 12, i2 = h * std::pow(w, 3) / 12;
  const double shear = 5.0 / 6 * g * area;
  const double expected_y = std::pow(length, 3) / (3 * e * i1) + length / shear;
  const double expected_z = std::pow(length, 3) / (3 * e * i2) + length / shear;
  EXPECT_NEAR(flexibility_y(1) / expected_y, 1.0, 1e-10);
  EXPECT_NEAR(flexibility_z(2) / expected_z, 1.0, 1e-10);
}

}  // namespace
}  // namespace rubdyn
