#include "beam_matrices.hpp"

namespace rubdyn::beam {

// Plane bending matrices on (w1, θ1, w2, θ2) with θ = dw/dz, shear parameter φ
// (Przemieniecki 1968; Friswell et al. 2010 eqs. 5.103-5.105).
Matrix4 plane_stiffness(double EI, double L, double phi) {
  const double c = EI / ((1.0 + phi) * L * L * L);
  Matrix4 k;
  k << 12, 6 * L, -12, 6 * L,                               //
      6 * L, (4 + phi) * L * L, -6 * L, (2 - phi) * L * L,  //
      -12, -6 * L, 12, -6 * L,                              //
      6 * L, (2 - phi) * L * L, -6 * L, (4 + phi) * L * L;
  return c * k;
}

Matrix4 plane_translational_mass(double rhoA, double L, double phi) {
  const double p2 = phi * phi;
  const double m1 = 13.0 / 35 + 7.0 / 10 * phi + p2 / 3;
  const double m2 = (11.0 / 210 + 11.0 / 120 * phi + p2 / 24) * L;
  const double m3 = 9.0 / 70 + 3.0 / 10 * phi + p2 / 6;
  const double m4 = (13.0 / 420 + 3.0 / 40 * phi + p2 / 24) * L;
  const double m5 = (1.0 / 105 + phi / 60 + p2 / 120) * L * L;
  const double m6 = (1.0 / 140 + phi / 60 + p2 / 120) * L * L;
  Matrix4 m;
  m << m1, m2, m3, -m4,  //
      m2, m5, m4, -m6,   //
      m3, m4, m1, -m2,   //
      -m4, -m6, -m2, m5;
  return rhoA * L / ((1 + phi) * (1 + phi)) * m;
}

// ∫ ρI N_θᵀ N_θ dz: rotary inertia of the cross-section rotation field.
Matrix4 plane_rotary_inertia(double rhoI, double L, double phi) {
  const double p2 = phi * phi;
  const double r1 = 6.0 / 5;
  const double r2 = (1.0 / 10 - phi / 2) * L;
  const double r3 = (2.0 / 15 + phi / 6 + p2 / 3) * L * L;
  const double r4 = (-1.0 / 30 - phi / 6 + p2 / 6) * L * L;
  Matrix4 m;
  m << r1, r2, -r1, r2,   //
      r2, r3, -r2, r4,    //
      -r1, -r2, r1, -r2,  //
      r2, r4, -r2, r3;
  return rhoI / (L * (1 + phi) * (1 + phi)) * m;
}

void add_plane(Matrix& target, const std::array<int, 4>& rows, const std::array<double, 4>& rs,
               const std::array<int, 4>& cols, const std::array<double, 4>& cs, const Matrix4& m) {
  for (int i = 0; i < 4; ++i)
    for (int j = 0; j < 4; ++j) target(rows[i], cols[j]) += rs[i] * cs[j] * m(i, j);
}

void add_rod(Matrix& target, int dof_a, int dof_b, double k11) {
  target(dof_a, dof_a) += k11;
  target(dof_b, dof_b) += k11;
  target(dof_a, dof_b) -= k11;
  target(dof_b, dof_a) -= k11;
}

void add_consistent_rod_mass(Matrix& target, int dof_a, int dof_b, double total) {
  target(dof_a, dof_a) += total / 3.0;
  target(dof_b, dof_b) += total / 3.0;
  target(dof_a, dof_b) += total / 6.0;
  target(dof_b, dof_a) += total / 6.0;
}

}  // namespace rubdyn::beam
