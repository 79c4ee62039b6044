// The Campbell diagram picture: damped natural frequency (Hz) against speed (rpm), forward
// branches solid, backward dashed, other kinds grey; n×/rev lines and critical speeds marked.
#pragma once

#include <filesystem>
#include <string>

#include "rubdyn/analysis/campbell.hpp"
#include "rubdyn/io/picture_style.hpp"

namespace rubdyn {

/// Writes `base`.png and (unless PngOnly) `base`.svg.
void plot_campbell(const CampbellResult& result, const std::string& title,
                   const std::filesystem::path& base, PictureStyle style = {});

}  // namespace rubdyn
