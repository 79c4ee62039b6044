#include "rubdyn/interaction/flexible_blade.hpp"

#include <fmt/format.h>
#include <Eigen/Eigenvalues>
#include <array>
#include <cmath>

#include "rubdyn/core/error.hpp"

namespace rubdyn {

double FlexibleBlade::frequency_at(double speed) const {
  return std::sqrt(frequency * frequency + southwell * speed * speed);
}

void FlexibleBlade::check(double max_speed) const {
  const auto positive = [](double v) { return v > 0 && std::isfinite(v); };
  if (!positive(modal_mass) || !positive(frequency) || !positive(radial_stiffness))
    throw ModelError(
        "flexible blades: the modal mass, the frequency and the radial stiffness must be > 0");
  if (!(damping_ratio >= 0 && std::isfinite(damping_ratio)) || !std::isfinite(southwell))
    throw ModelError(
        "flexible blades: the damping ratio must be >= 0 and the Southwell "
        "coefficient finite");
  if (!(frequency * frequency + southwell * max_speed * max_speed > 0))
    throw ModelError(fmt::format(
        "flexible blades: the Southwell coefficient {} makes the tangential mode unstable at {} "
        "rad/s (ω₀² + S Ω² ≤ 0)",
        southwell, max_speed));
  // The tip's radial motion in the rotating frame has the stiffness k_r − m Ω²: far above zero.
  if (!(radial_stiffness > 100 * modal_mass * max_speed * max_speed))
    throw ModelError(fmt::format(
        "flexible blades: the radial stiffness {} is not well above m Ω² = {} at {} rad/s (100 "
        "times is needed): the blade would stretch under its own spin",
        radial_stiffness, modal_mass * max_speed * max_speed, max_speed));
}

namespace {

// Hermite cubic shape functions on (w₁, θ₁, w₂, θ₂) of an element of length l at ξ ∈ [0, 1],
// and their first and second derivatives along the span.
struct Shape {
  Eigen::Vector4d n, d1, d2;
};
Shape hermite(double xi, double l) {
  Shape s;
  const double x2 = xi * xi, x3 = x2 * xi;
  s.n << 1 - 3 * x2 + 2 * x3, l * (xi - 2 * x2 + x3), 3 * x2 - 2 * x3, l * (x3 - x2);
  s.d1 << (-6 * xi + 6 * x2) / l, 1 - 4 * xi + 3 * x2, (6 * xi - 6 * x2) / l, 3 * x2 - 2 * xi;
  s.d2 << (-6 + 12 * xi) / (l * l), (-4 + 6 * xi) / l, (6 - 12 * xi) / (l * l), (6 * xi - 2) / l;
  return s;
}

// 4-point Gauss–Legendre on [0, 1]: exact for the tension's degree-6 integrand.
constexpr std::array<double, 4> kGaussPoint = {0.0694318442029737, 0.3300094782075719,
                                               0.6699905217924281, 0.9305681557970263};
constexpr std::array<double, 4> kGaussWeight = {0.1739274225687269, 0.3260725774312731,
                                                0.3260725774312731, 0.1739274225687269};

// The clamped beam's matrices on the free DOFs (w, θ at nodes 1 … n): bending stiffness K,
// mass M and the tension's stiffness per Ω², K_T₁.
struct BeamMatrices {
  Matrix stiffness, mass, tension;
};
BeamMatrices assemble(const BladeBeam& b) {
  if (!(b.hub_radius >= 0) || !(b.length > 0) || !(b.youngs_modulus > 0) || !(b.density > 0) ||
      !(b.area > 0) || !(b.inertia > 0) || b.elements < 1 || b.elements > 10000)
    throw ModelError(
        "blade beam: the length, Young's modulus, density, area and inertia must be > 0, the hub "
        "radius >= 0, and 1 to 10000 elements");
  const int n = 2 * (b.elements + 1);
  BeamMatrices m{Matrix::Zero(n, n), Matrix::Zero(n, n), Matrix::Zero(n, n)};
  const double l = b.length / b.elements, tip = b.hub_radius + b.length;
  const double rho_a = b.density * b.area, ei = b.youngs_modulus * b.inertia;
  for (int e = 0; e < b.elements; ++e) {
    const double r0 = b.hub_radius + e * l;
    for (std::size_t g = 0; g < kGaussPoint.size(); ++g) {
      const Shape s = hermite(kGaussPoint[g], l);
      const double r = r0 + kGaussPoint[g] * l, w = kGaussWeight[g] * l;
      const double tension = 0.5 * rho_a * (tip * tip - r * r);  // per Ω²
      m.stiffness.block<4, 4>(2 * e, 2 * e) += w * ei * s.d2 * s.d2.transpose();
      m.mass.block<4, 4>(2 * e, 2 * e) += w * rho_a * s.n * s.n.transpose();
      m.tension.block<4, 4>(2 * e, 2 * e) += w * tension * s.d1 * s.d1.transpose();
    }
  }
  // Clamped at the root: drop w₀ and θ₀.
  const auto free = [n](const Matrix& a) { return Matrix(a.bottomRightCorner(n - 2, n - 2)); };
  return {free(m.stiffness), free(m.mass), free(m.tension)};
}

}  // namespace

Vector blade_beam_frequencies(const BladeBeam& beam, double speed, BladeBending plane, int count) {
  const BeamMatrices m = assemble(beam);
  const double softening = plane == BladeBending::Tangential ? 1.0 : 0.0;
  const Matrix k = m.stiffness + speed * speed * (m.tension - softening * m.mass);
  Eigen::GeneralizedSelfAdjointEigenSolver<Matrix> solver(k, m.mass);
  if (solver.info() != Eigen::Success)
    throw ModelError("blade beam: the eigenproblem did not converge");
  const Index kept = std::min<Index>(count, solver.eigenvalues().size());
  Vector omega(kept);
  for (Index i = 0; i < kept; ++i) {
    const double lambda = solver.eigenvalues()[i];
    if (!(lambda > 0))
      throw ModelError(fmt::format(
          "blade beam: mode {} is unstable at {} rad/s (the spin overcomes its stiffness)", i + 1,
          speed));
    omega[i] = std::sqrt(lambda);
  }
  return omega;
}

FlexibleBlade flexible_blade_from_beam(const BladeBeam& beam, double damping_ratio) {
  const BeamMatrices m = assemble(beam);
  Eigen::GeneralizedSelfAdjointEigenSolver<Matrix> solver(m.stiffness, m.mass);
  if (solver.info() != Eigen::Success)
    throw ModelError("blade beam: the eigenproblem did not converge");
  Vector phi = solver.eigenvectors().col(0);
  phi /= phi[phi.size() - 2];  // the tip's deflection w_n = 1
  FlexibleBlade blade;
  blade.modal_mass = phi.dot(m.mass * phi);
  blade.frequency = std::sqrt(solver.eigenvalues()[0]);
  blade.southwell = phi.dot(m.tension * phi) / blade.modal_mass - 1;
  blade.radial_stiffness = beam.youngs_modulus * beam.area / beam.length;
  blade.damping_ratio = damping_ratio;
  return blade;
}

}  // namespace rubdyn
