#include "io/detail/gnuplot.hpp"

#include <fmt/format.h>
#include <sys/wait.h>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <fstream>
#include <sstream>
#include <stdexcept>
#include <string_view>
#include <vector>

#include "io/detail/atomic_file.hpp"

namespace rubdyn {
namespace {

// Runs gnuplot on a script file (not a pipe: a gnuplot that exits early must not kill rubdyn with
// SIGPIPE). Every temporary is removed whatever happens.
void run(const std::string& script, const std::filesystem::path& base_tmp) {
  std::filesystem::path script_file = base_tmp, log = base_tmp;
  script_file += ".gp";
  log += ".log";
  struct Cleanup {
    std::vector<std::filesystem::path> files;
    ~Cleanup() {
      std::error_code ec;
      for (const auto& f : files) std::filesystem::remove(f, ec);
    }
  } cleanup{{script_file, log}};
  {
    std::ofstream out(script_file, std::ios::binary);
    out << script;
    if (!out) throw std::runtime_error("cannot write the gnuplot script " + script_file.string());
  }
  const std::string command = fmt::format(
      "gnuplot {} > {} 2>&1", gnuplot_quote(script_file.string()), gnuplot_quote(log.string()));
  const int status = std::system(command.c_str());
  if (status != 0) {
    std::ifstream in(log);
    std::stringstream message;
    message << in.rdbuf();
    if (WIFEXITED(status) && WEXITSTATUS(status) == 127)
      throw std::runtime_error("gnuplot is not installed (Debian package gnuplot-nox)");
    throw std::runtime_error(fmt::format("gnuplot failed: {}", message.str()));
  }
}

}  // namespace

std::string gnuplot_quote(const std::string& text) {
  std::string out = "'";
  for (char c : text) out += c == '\'' ? std::string("''") : std::string(1, c);
  return out + "'";
}

std::string gnuplot_datablock(const std::string& name,
                              const std::vector<std::vector<double>>& rows) {
  std::string out = fmt::format("${} << EOD\n", name);
  for (const auto& row : rows) {
    for (std::size_t i = 0; i < row.size(); ++i)
      out += fmt::format("{}{:.10g}", i ? " " : "", row[i]);
    out += "\n";
  }
  return out + "EOD\n";
}

void remove_pictures(const std::filesystem::path& base) {
  std::error_code ec;
  for (const char* ext : {".png", ".svg"}) {
    std::filesystem::path f = base;
    f += ext;
    std::filesystem::remove(f, ec);
  }
}

void render_gnuplot(const std::string& body, const std::filesystem::path& base, int width,
                    int height, PictureStyle style) {
  width = static_cast<int>(std::lround(width * style.scale));
  height = static_cast<int>(std::lround(height * style.scale));
  struct Target {
    const char* extension;
    std::string terminal;
  };
  const Target targets[] = {
      {".png", fmt::format("set terminal pngcairo size {},{} enhanced font 'DejaVu Sans,11'", width,
                           height)},
      {".svg", fmt::format("set terminal svg size {},{} enhanced font 'DejaVu Sans,11' background "
                           "'white'",
                           width, height)},
  };
  for (const Target& t : targets) {
    if (!style.svg && std::string_view(t.extension) == ".svg") continue;
    std::filesystem::path file = base;
    file += t.extension;
    const std::filesystem::path tmp = temporary_path_for(file);
    try {
      run(fmt::format("{}\nset output {}\n{}\nunset output\n", t.terminal,
                      gnuplot_quote(tmp.string()), body),
          tmp);
    } catch (...) {
      std::error_code ec;
      std::filesystem::remove(tmp, ec);
      throw;
    }
    commit_temporary(tmp, file);
  }
}

}  // namespace rubdyn
