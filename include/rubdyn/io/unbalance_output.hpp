// Serialises and draws an unbalance response (analysis/unbalance_response.hpp): a CSV table, a
// Bode picture (amplitude and phase lag against speed) and a polar (Nyquist) picture.
#pragma once

#include <filesystem>
#include <string>
#include <vector>

#include "rubdyn/analysis/unbalance_response.hpp"
#include "rubdyn/model/rotor_model.hpp"

namespace rubdyn {

struct UnbalanceReport {
  const RotorModel* model = nullptr;  ///< for node ids and unit names
  const UnbalanceResponse* response = nullptr;
  std::vector<Index> probes;    ///< node positions (0-based) to report
  double reference_angle = 0;   ///< φ_ref (rad): the phase lags are read against Ωt + φ_ref
  std::string reference_label;  ///< what φ_ref is, for the pictures ("unbalance at node 1")
  std::vector<double> critical_speeds_rpm;  ///< marked on the pictures; may be empty
};

/// One row per (speed, probe): speed_rpm, speed_rad_s, node (the user's id), ux_amplitude_<L>,
/// ux_phase_lag_deg, uy_amplitude_<L>, uy_phase_lag_deg, major_semi_axis_<L>, with <L> the
/// model's length unit. Phase lags in (−180, 180] (see phase_lag_deg).
std::string unbalance_csv(const UnbalanceReport& report);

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
