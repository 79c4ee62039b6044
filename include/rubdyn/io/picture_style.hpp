// How the io library renders a picture (Campbell diagrams, transient histories, sweep plots):
// which files it writes and how large.
#pragma once

#include "rubdyn/core/units.hpp"  // SpeedUnit

namespace rubdyn {

/// How a picture is rendered: `scale` multiplies its size in pixels; reports that embed
/// pictures need small PNGs only (the committed report stays a few MB).
struct PictureStyle {
  bool svg = true;
  double scale = 1.0;
  SpeedUnit speeds = SpeedUnit::Rpm;
};
inline constexpr PictureStyle kReportPicture{false, 0.5};

}  // namespace rubdyn
