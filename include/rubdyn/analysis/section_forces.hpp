// Internal forces along the shafts: the shear forces, bending moments, axial force and torque that
// each shaft element carries at its two ends, from a static deflection or a harmonic (unbalance,
// frequency) response (theory.md §4.6).
//
// The resultant S at a section is what the part of the rotor beyond the section (larger z)
// exerts on the part before it (smaller z), in the global frame: (Fx, Fy, Fz, Mx, My, Mz) =
// (shear x, shear y, axial force (tension > 0), bending moment about x, bending moment about y,
// torque). An element's ends carry f_e, the forces its nodes exert on it, from its own equation
// of motion: f_e = K_e q_e + C_e q̇_e + Ω_e G_e q̇_e + M_e q̈_e − F_e (F_e its share of gravity),
// so the values at the nodes balance the loads, disks and supports there exactly. At the end
// with the smaller z, S = −f_e there; at the end with the larger z, S = f_e there.
#pragma once

#include <vector>

#include "rubdyn/analysis/linear_system.hpp"
#include "rubdyn/model/rotor_model.hpp"

namespace rubdyn {

using SectionResultant = Eigen::Matrix<double, 6, 1>;
using HarmonicSectionResultant = Eigen::Matrix<Complex, 6, 1>;

/// One shaft element's two end sections, ordered along z.
template <class Resultant>
struct ShaftSectionForces {
  std::size_t element = 0;   ///< position in model.elements()
  Index start = 0, end = 0;  ///< node positions: start has the smaller z
  Resultant at_start;        ///< S just after the start node (z_start⁺)
  Resultant at_end;          ///< S just before the end node (z_end⁻)
};

/// The static section forces of every shaft element (TimoshenkoShaft), in model order, under
/// the static deflection `q` (all DOFs, e.g. static_deflection's) with the uniform acceleration
/// `gravity` (length/s², the LoadSet's) acting on the shafts' own mass. Throws ModelError if q
/// is not of the model's size.
std::vector<ShaftSectionForces<SectionResultant>> static_section_forces(
    const RotorModel& model, const Vector& q, const Eigen::Vector3d& gravity);

/// The amplitudes of the section forces under the harmonic response q(t) = Re(Q e^{iωt}), the
/// reference spool at Ω: f_e = (K_e − ω² M_e + iω (C_e + Ω r_e G_e)) Q_e, with r_e the element's
/// spool ratio. C_e is the element's own damping (its Rayleigh terms, its loss factor g_e) and its
/// share of the model's: Rayleigh α M_e + β K_e, or structural (g / ω_ref) K_e (ω_ref: `system`'s
/// reference frequency). Modal damping is a property
/// of the whole model, not of an element: its forces are left out (`modal_damping_left_out`).
struct HarmonicSectionForcesResult {
  std::vector<ShaftSectionForces<HarmonicSectionResultant>> elements;
  bool modal_damping_left_out = false;
};
HarmonicSectionForcesResult harmonic_section_forces(const RotorModel& model,
                                                    const LinearRotorSystem& system,
                                                    const ComplexVector& amplitudes,
                                                    double frequency, double spin_speed);

/// The same for several responses (amplitudes[j] at frequencies[j] and spin_speeds[j], e.g. an
/// unbalance response's speeds), the element matrices formed once for all. Throws ModelError
/// unless the three lists have one length.
std::vector<HarmonicSectionForcesResult> harmonic_section_forces(
    const RotorModel& model, const LinearRotorSystem& system,
    const std::vector<ComplexVector>& amplitudes, const std::vector<double>& frequencies,
    const std::vector<double>& spin_speeds);

}  // namespace rubdyn
