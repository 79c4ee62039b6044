// Pieces the response pictures share: the colour of the i-th curve, a plot command of several
// curves, and phases unwrapped along a curve.
#pragma once

#include <cstddef>
#include <string>
#include <vector>

#include "rubdyn/io/picture_style.hpp"

namespace rubdyn {

/// The i-th of six colours that stay apart in print, cycled.
const char* series_colour(std::size_t i);

/// `plot A, \ B, \ C` and a newline.
std::string join_plots(const std::vector<std::string>& plots);

/// A speed (rad/s) in the pictures' unit, the unit's name, and a frequency (rad/s) in the
/// matching unit (Hz beside rpm, rad/s beside rad/s) with its name.
double speed_in(SpeedUnit unit, double rad_s);
const char* speed_unit_name(SpeedUnit unit);
double frequency_in(SpeedUnit unit, double rad_s);
const char* frequency_unit_name(SpeedUnit unit);
/// "3013 rpm" or "315.5 rad/s".
std::string speed_text(SpeedUnit unit, double rad_s);

/// Removes the ±360° jumps of a sequence of wrapped phases (degrees). A jump of exactly 180° (an
/// undamped resonance) counts as a growing lag, the limit of light damping.
std::vector<double> unwrap_degrees(const std::vector<double>& wrapped);

}  // namespace rubdyn
