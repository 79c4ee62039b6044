// Writes a stability map (study/stability_map.hpp) into a folder: stability.csv (steady rub and
// largest growth rate per case), onset.csv (onset per curve), the growth-rate picture and
// summary.json (last, so a folder with a summary is complete).
#pragma once

#include <string>

#include "rubdyn/study/stability_map.hpp"

namespace rubdyn {

/// `pictures` false: no gnuplot run (the tables only).
void write_stability_outputs(const SweepDefinition& sweep, const StabilityMap& map,
                             const std::string& dir, bool pictures = true);

}  // namespace rubdyn
