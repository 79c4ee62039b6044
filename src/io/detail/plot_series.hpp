// Pieces the response pictures share: the colour of the i-th curve, a plot command of several
// curves, phases unwrapped along a curve, and the rows of a long history worth drawing.
#pragma once

#include <cstddef>
#include <functional>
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

/// The rows of a history of `count` rows to draw against time: all of them up to 3·`buckets`;
/// beyond, in each of `buckets` runs of consecutive rows, the first and the rows of the least
/// and the largest value of each curve (`curves[c](row)`), in order. A picture of them is the
/// picture of the whole history at that width: every peak and trough is kept.
std::vector<std::size_t> envelope_rows(
    std::size_t count, std::size_t buckets,
    const std::vector<std::function<double(std::size_t)>>& curves);

/// Every n-th row of `count` and the last, at most about `most` of them (a curve drawn against
/// another, an orbit, where no row is a peak of its own).
std::vector<std::size_t> strided_rows(std::size_t count, std::size_t most);

}  // namespace rubdyn
