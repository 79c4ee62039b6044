// Beam matrices shared by the shaft and the frame beam: the plane bending matrices on
// (w1, θ1, w2, θ2) with θ = dw/ds and shear parameter φ (Przemieniecki 1968; Friswell et al.
// 2010 eqs. 5.103-5.105), and the bar (axial, torsion) matrices. Internal to the elements.
#pragma once

#include <array>

#include "rubdyn/core/types.hpp"

namespace rubdyn::beam {

using Matrix4 = Eigen::Matrix4d;

/// Bending stiffness of flexural rigidity `EI` (force·length²) over length `L`.
Matrix4 plane_stiffness(double EI, double L, double phi);
/// ∫ ρA N_wᵀ N_w ds: the translational mass of mass per length `rhoA`.
Matrix4 plane_translational_mass(double rhoA, double L, double phi);
/// ∫ ρI N_θᵀ N_θ ds: rotary inertia of the cross-section rotation field.
Matrix4 plane_rotary_inertia(double rhoI, double L, double phi);

inline constexpr std::array<double, 4> kPlus = {1, 1, 1, 1};

/// target(rows, cols) += rs_i cs_j m(i, j): a plane matrix placed on signed local DOFs.
void add_plane(Matrix& target, const std::array<int, 4>& rows, const std::array<double, 4>& rs,
               const std::array<int, 4>& cols, const std::array<double, 4>& cs, const Matrix4& m);
/// A bar of stiffness `k11` between local DOFs `dof_a` and `dof_b`.
void add_rod(Matrix& target, int dof_a, int dof_b, double k11);
/// The consistent (linear) mass of a bar of total mass (or inertia) `total`.
void add_consistent_rod_mass(Matrix& target, int dof_a, int dof_b, double total);

}  // namespace rubdyn::beam
