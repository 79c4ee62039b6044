// Renders pictures with gnuplot (PNG through pngcairo and SVG): gnuplot is started directly, no
// shell, on a script file, and writes the picture to its standard output.
// Each picture is written to a temporary name and renamed when gnuplot has succeeded.
#pragma once

#include <filesystem>
#include <string>
#include <vector>

#include "rubdyn/io/picture_style.hpp"

namespace rubdyn {

/// A gnuplot datablock: `$name << EOD` followed by rows.
std::string gnuplot_datablock(const std::string& name,
                              const std::vector<std::vector<double>>& rows);

/// Quotes a string for a gnuplot script as data: single quotes, embedded quotes doubled, control
/// characters (line breaks included) replaced by spaces, so no text can become a command.
std::string gnuplot_quote(const std::string& text);

/// Removes `base`.png and `base`.svg of an earlier run, so that a picture that fails now cannot
/// be mistaken for the current one.
void remove_pictures(const std::filesystem::path& base);

/// Runs `body` (everything after terminal and output) once per file of `base` + ".png" / ".svg".
/// Throws std::runtime_error with gnuplot's message if it is missing or fails.
void render_gnuplot(const std::string& body, const std::filesystem::path& base, int width = 1200,
                    int height = 800, PictureStyle style = {});

}  // namespace rubdyn
