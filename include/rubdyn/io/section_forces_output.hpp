// Tables and pictures of the section forces along the shafts (analysis/section_forces.hpp):
// from `rubdyn static` the shear and bending-moment diagrams, from `rubdyn unbalance` their
// amplitudes per speed and the largest over the speeds along the rotor.
#pragma once

#include <filesystem>
#include <string>

#include "rubdyn/analysis/section_forces.hpp"
#include "rubdyn/io/unbalance_output.hpp"

namespace rubdyn {

/// One row per element end, along the model's shaft elements: element (its 1-based number
/// among the model's elements), node (the user's id), z_<L>, side (start or end of the element,
/// by z), shear_x_<F>, shear_y_<F>, axial_force_<F> (tension > 0), moment_x_<M>, moment_y_<M>,
/// torque_<M>, shear_<F> = |(Sx, Sy)|, bending_moment_<M> = |(Mx, My)|.
std::string static_section_forces_csv(const RotorModel& model,
                                      const std::vector<ShaftSectionForces<SectionResultant>>& s);

/// Shear and bending-moment diagrams, `base`.png and `base`.svg: Sx, Sy on top and Mx, My below,
/// against z, each element drawn from its start to its end value.
void plot_static_section_forces(const RotorModel& model,
                                const std::vector<ShaftSectionForces<SectionResultant>>& s,
                                const std::string& title, const std::filesystem::path& base);

/// The section forces of an unbalance response at every speed of `report`.
struct UnbalanceSectionForces {
  std::vector<HarmonicSectionForcesResult> per_speed;
  bool modal_damping_left_out = false;
};
UnbalanceSectionForces unbalance_section_forces(const UnbalanceReport& report,
                                                const LinearRotorSystem& system);

/// One row per (speed, element end): speed_rpm, speed_rad_s, element, node, z_<L>, side,
/// shear_major_<F> and bending_moment_major_<M> (the major semi-axes of the in-plane force's and
/// moment's orbits, as unbalance_supports.csv's), axial_force_amplitude_<F>,
/// torque_amplitude_<M>.
std::string unbalance_section_forces_csv(const UnbalanceReport& report,
                                         const UnbalanceSectionForces& forces);

/// Along z, the largest over the speeds of the shear's and the bending moment's major semi-axes
/// (the envelope a shaft is sized for), `base`.png and `base`.svg.
void plot_unbalance_section_forces(const UnbalanceReport& report,
                                   const UnbalanceSectionForces& forces, const std::string& title,
                                   const std::filesystem::path& base);

}  // namespace rubdyn
