#include "rubdyn/io/gnuplot.hpp"

#include <fmt/format.h>
#include <sys/wait.h>
#include <cstdio>
#include <stdexcept>

#include "rubdyn/io/atomic_file.hpp"

namespace rubdyn {
namespace {

void run(const std::string& script, const std::filesystem::path& log) {
  const std::string command = fmt::format("gnuplot > {} 2>&1", gnuplot_quote(log.string()));
  FILE* pipe = ::popen(command.c_str(), "w");
  if (pipe == nullptr) throw std::runtime_error("cannot start gnuplot");
  std::fwrite(script.data(), 1, script.size(), pipe);
  const int status = ::pclose(pipe);
  if (status != 0) {
    std::string message;
    if (FILE* f = std::fopen(log.c_str(), "r")) {
      char buffer[4096];
      const std::size_t n = std::fread(buffer, 1, sizeof buffer, f);
      message.assign(buffer, n);
      std::fclose(f);
    }
    std::filesystem::remove(log);
    if (WIFEXITED(status) && WEXITSTATUS(status) == 127)
      throw std::runtime_error("gnuplot is not installed (Debian package gnuplot-nox)");
    throw std::runtime_error(fmt::format("gnuplot failed: {}", message));
  }
  std::filesystem::remove(log);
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

void render_gnuplot(const std::string& body, const std::filesystem::path& base, int width,
                    int height) {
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
    std::filesystem::path file = base;
    file += t.extension;
    const std::filesystem::path tmp = temporary_path_for(file);
    std::filesystem::path log = tmp;
    log += ".log";
    run(fmt::format("{}\nset output {}\n{}\nunset output\n", t.terminal,
                    gnuplot_quote(tmp.string()), body),
        log);
    commit_temporary(tmp, file);
  }
}

}  // namespace rubdyn
