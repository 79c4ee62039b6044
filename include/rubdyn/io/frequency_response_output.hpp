// Serialises and draws a frequency response to fixed-direction harmonic forces
// (analysis/unbalance_response.hpp, frequency_response): a CSV table and a Bode picture of the
// chosen response DOFs. With a unit force the amplitudes are receptances (response per force).
#pragma once

#include <filesystem>
#include <string>
#include <vector>

#include "rubdyn/analysis/unbalance_response.hpp"
#include "rubdyn/io/picture_style.hpp"
#include "rubdyn/model/rotor_model.hpp"

namespace rubdyn {

struct FrequencyResponseReport {
  const RotorModel* model = nullptr;  ///< for node ids and unit names
  const FrequencyResponse* response = nullptr;
  std::vector<Index> responses;  ///< global DOFs (node position · 6 + component) to report
  SpeedUnit frequency_unit = SpeedUnit::Rpm;  ///< the picture's axis: Hz (Rpm) or rad/s (RadS)
};

/// The unit of a response at `dof`: the model's length unit for ux, uy, uz; rad for rx, ry, rz.
std::string response_unit(const RotorModel& model, Index dof);

/// One row per frequency: frequency_hz, frequency_rad_s, then per response DOF
/// n<id>_<dof>_amplitude_<U>, n<id>_<dof>_phase_deg, n<id>_<dof>_real_<U>, n<id>_<dof>_imag_<U>
/// with <U> its unit (response_unit). The response is q(t) = Re(Q e^{iωt}): the phase is arg Q
/// in (−180, 180], against the forces' phase reference (a lag is negative).
std::string frequency_response_csv(const FrequencyResponseReport& report);

/// Bode picture, `base`.png and `base`.svg: on top the amplitude of every response DOF against
/// the excitation frequency (Hz) on a log axis, displacements and rotations on their own axes
/// when both are asked for; below the phases, unwrapped along frequency. Frequency 0 is drawn
/// (a static response) unless every amplitude there is zero.
void plot_frequency_response(const FrequencyResponseReport& report, const std::string& title,
                             const std::filesystem::path& base);

}  // namespace rubdyn
