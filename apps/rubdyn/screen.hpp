// What a command prints on standard output. With -q it prints nothing there: warnings, errors and
// a run's failure still go to standard error, and the exit code says how the command ended.
#pragma once

#include <fmt/format.h>
#include <cstdio>
#include <utility>

namespace rubdyn::cli {

/// The options every command takes: -q and, where it draws, --no-pictures.
struct ScreenOptions {
  bool quiet = false;        ///< -q: nothing on standard output
  bool no_pictures = false;  ///< --no-pictures: tables and data only, no gnuplot run
};

class Screen {
 public:
  explicit Screen(bool quiet) : quiet_(quiet) {}

  template <class... Args>
  void print(fmt::format_string<Args...> format, Args&&... args) const {
    if (!quiet_) fmt::print(format, std::forward<Args>(args)...);
  }
  /// What the user must hear even with -q (why a run ended early, a failed check): on standard
  /// output as usual, on standard error with -q.
  template <class... Args>
  void problem(fmt::format_string<Args...> format, Args&&... args) const {
    fmt::print(quiet_ ? stderr : stdout, format, std::forward<Args>(args)...);
  }
  bool quiet() const { return quiet_; }

 private:
  bool quiet_;
};

}  // namespace rubdyn::cli
