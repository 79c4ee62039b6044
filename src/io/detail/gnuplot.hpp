// Renders pictures with gnuplot (PNG through pngcairo and SVG): gnuplot is started directly, no
// shell, on a script file, and writes each picture to a descriptor it inherits.
// Each picture is written to a temporary name and renamed when gnuplot has succeeded.
#pragma once

#include <filesystem>
#include <memory>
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

/// Pictures drawn together: every PNG by one gnuplot process, every SVG by another, the two
/// running side by side (and beside the caller, between start and finish). The start of
/// gnuplot's PNG terminal (its fonts) costs about as much as drawing a picture.
class PictureBatch {
 public:
  PictureBatch();
  /// Waits for processes still running; pictures not committed are removed.
  ~PictureBatch();
  PictureBatch(const PictureBatch&) = delete;
  PictureBatch& operator=(const PictureBatch&) = delete;

  /// `body` is everything after terminal and output; the picture goes to `base` + ".png" (and
  /// ".svg" unless style.svg is false). Before start only.
  void add(std::string body, std::filesystem::path base, int width = 1200, int height = 800,
           PictureStyle style = {});
  /// Starts gnuplot now, in `dir`, for pictures that will all be in `dir`: the processes start
  /// and load their fonts while the caller computes what to draw. Optional; a failure to start
  /// is thrown by start().
  void open(const std::filesystem::path& dir);
  /// Starts gnuplot (or, opened, hands it the pictures). Throws std::runtime_error if it is
  /// missing or cannot be started.
  void start();
  /// Waits for gnuplot (starting it first if needed) and writes the pictures of each process
  /// that succeeded. Throws std::runtime_error with gnuplot's message for one that failed.
  void finish();

 private:
  struct Picture {
    std::string body;
    std::filesystem::path base;
    int width, height;
    PictureStyle style;
  };
  struct Process;
  std::vector<Picture> pictures_;
  std::vector<std::unique_ptr<Process>> processes_;  // opened: [0] draws the PNGs, [1] the SVGs
  std::filesystem::path folder_;                     // where it was opened
  std::string open_error_;
  bool started_ = false;
};

/// Runs `body` (everything after terminal and output) once per file of `base` + ".png" / ".svg".
/// Throws std::runtime_error with gnuplot's message if it is missing or fails.
void render_gnuplot(const std::string& body, const std::filesystem::path& base, int width = 1200,
                    int height = 800, PictureStyle style = {});

}  // namespace rubdyn
