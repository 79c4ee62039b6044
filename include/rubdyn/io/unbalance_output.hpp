// Serialises and draws an unbalance response (analysis/unbalance_response.hpp): a CSV table, a
// Bode picture (amplitude and phase lag against speed) and a polar (Nyquist) picture.
#pragma once

#include <filesystem>
#include <string>
#include <vector>

#include "rubdyn/analysis/unbalance_response.hpp"
#include "rubdyn/io/picture_style.hpp"
#include "rubdyn/model/rotor_model.hpp"

namespace rubdyn {

struct UnbalanceReport {
  const RotorModel* model = nullptr;  ///< for node ids and unit names
  const UnbalanceResponse* response = nullptr;
  std::vector<Index> probes;    ///< node positions (0-based) to report
  double reference_angle = 0;   ///< φ_ref (rad): the phase lags are read against Ωt + φ_ref
  std::string reference_label;  ///< what φ_ref is, for the pictures ("unbalance at node 1")
  std::vector<double> critical_speeds_rpm;  ///< marked on the pictures; may be empty
  SpeedUnit speed_unit = SpeedUnit::Rpm;    ///< the pictures' speed axes (the user's unit)
};

/// One row per (speed, probe): speed_rpm, speed_rad_s, node (the user's id), ux_amplitude_<L>,
/// ux_phase_lag_deg, uy_amplitude_<L>, uy_phase_lag_deg, major_semi_axis_<L>, with <L> the
/// model's length unit. Phase lags in (−180, 180] (see phase_lag_deg).
std::string unbalance_csv(const UnbalanceReport& report);

/// A support's steady load (support_load_amplitude) read as orbits, as a node's displacement is
/// (node_orbit): the in-plane force (fx, fy) and bending moment (mx, my) with their amplitudes,
/// phase lags behind the reference and semi-axes, and the axial force and torque amplitudes.
struct SupportLoadOrbits {
  NodeOrbit force;   ///< force unit
  NodeOrbit moment;  ///< moment unit
  double axial_force = 0, torque = 0;
};
SupportLoadOrbits support_load_orbits(const Eigen::Matrix<Complex, 6, 1>& load,
                                      double reference_angle);

/// One row per (speed, support): speed_rpm, speed_rad_s, support (its name), node (its first
/// node's id), fx_amplitude_<F>, fx_phase_lag_deg, fy_amplitude_<F>, fy_phase_lag_deg,
/// radial_force_major_<F> (the major semi-axis of the force's orbit), fz_amplitude_<F>,
/// mx_amplitude_<M>, my_amplitude_<M>, bending_moment_major_<M>, mz_amplitude_<M>: the load each
/// support transmits, (K_e + iΩ C_e) Q at its first node (analysis/support_loads.hpp), with <F>
/// and <M> the model's force and moment units. Phase lags as unbalance_csv's.
std::string unbalance_supports_csv(const UnbalanceReport& report);

/// Support-load picture, `base`.png and `base`.svg: on top the radial force of every support
/// (its orbit's major semi-axis) against rpm, below the bending moment, log axes; critical
/// speeds marked.
void plot_unbalance_supports(const UnbalanceReport& report, const std::string& title,
                             const std::filesystem::path& base);

/// Bode picture, `base`.png and `base`.svg: on top the amplitude of ux (solid) and uy (dashed)
/// of every probe against rpm on a log axis, below the phase lags, unwrapped along speed so the
/// curves are continuous through ±180°. Critical speeds as vertical dotted lines. Speed 0 (no
/// response) is left out.
void plot_unbalance_bode(const UnbalanceReport& report, const std::string& title,
                         const std::filesystem::path& base);

/// Polar (Nyquist) picture of ux at node position `probe`: Re against Im of X·e^{−iφ_ref}
/// (so a response in phase with the reference lies on the positive real axis and a lag turns
/// it clockwise), equal scales, a few speeds labelled, critical speeds marked on the curve.
void plot_unbalance_polar(const UnbalanceReport& report, Index probe, const std::string& title,
                          const std::filesystem::path& base);

}  // namespace rubdyn
