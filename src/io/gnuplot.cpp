#include "io/detail/gnuplot.hpp"

#include <fcntl.h>
#include <fmt/format.h>
#include <spawn.h>
#include <sys/wait.h>
#include <unistd.h>
#include <cctype>
#include <cerrno>
#include <cmath>
#include <cstdio>
#include <cstring>
#include <fstream>
#include <sstream>
#include <stdexcept>
#include <string_view>
#include <vector>

#include "io/detail/atomic_file.hpp"

namespace rubdyn {
namespace {

// Runs gnuplot on a script file, started directly (no shell: nothing of the input is ever a
// command line), with the picture on its standard output, which is `picture`'s descriptor (so the
// script names no path), and its messages into a log. A file, not a pipe, carries the script: a
// gnuplot that exits early must not kill rubdyn with SIGPIPE. Script and log are temporaries
// too, removed whatever happens.
void run(const std::string& script, TemporaryFile& picture) {
  std::filesystem::path script_name = picture.target(), log_name = picture.target();
  script_name += ".gp";
  log_name += ".log";
  TemporaryFile script_file(script_name), log(log_name);
  script_file.write(script);
  posix_spawn_file_actions_t files;
  posix_spawn_file_actions_init(&files);
  struct Actions {
    posix_spawn_file_actions_t* a;
    ~Actions() { posix_spawn_file_actions_destroy(a); }
  } actions{&files};
  posix_spawn_file_actions_addopen(&files, STDIN_FILENO, "/dev/null", O_RDONLY, 0);
  posix_spawn_file_actions_adddup2(&files, picture.descriptor(), STDOUT_FILENO);
  posix_spawn_file_actions_adddup2(&files, log.descriptor(), STDERR_FILENO);
  std::string program = "gnuplot", script_arg = script_file.path().string();
  char* argv[] = {program.data(), script_arg.data(), nullptr};
  pid_t pid = 0;
  const int spawned = posix_spawnp(&pid, "gnuplot", &files, nullptr, argv, environ);
  if (spawned == ENOENT)
    throw std::runtime_error("gnuplot is not installed (Debian package gnuplot-nox)");
  if (spawned != 0)
    throw std::runtime_error(fmt::format("cannot start gnuplot: {}", std::strerror(spawned)));
  int status = 0;
  while (waitpid(pid, &status, 0) < 0)
    if (errno != EINTR) throw std::runtime_error("lost the gnuplot process");
  if (!WIFEXITED(status) || WEXITSTATUS(status) != 0) {
    std::ifstream in(log.path());
    std::stringstream message;
    message << in.rdbuf();
    std::string text = message.str();
    while (!text.empty() && std::isspace(static_cast<unsigned char>(text.back()))) text.pop_back();
    if (text.empty())
      text = WIFSIGNALED(status) ? fmt::format("killed by signal {}", WTERMSIG(status))
                                 : fmt::format("exit code {}", WEXITSTATUS(status));
    throw std::runtime_error(
        fmt::format("gnuplot failed on {}: {}", picture.target().string(), text));
  }
}

}  // namespace

std::string gnuplot_quote(const std::string& text) {
  // Inside single quotes gnuplot interprets nothing but the quote, which is doubled; a line
  // break would end the string and make the rest a command, so every control character becomes
  // a space.
  std::string out = "'";
  for (const char c : text) {
    const auto u = static_cast<unsigned char>(c);
    if (c == '\'')
      out += "''";
    else if (u < 0x20 || u == 0x7f)
      out += ' ';
    else
      out += c;
  }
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
    TemporaryFile picture(file);  // removed if gnuplot fails
    run(fmt::format("{}\n{}\n", t.terminal, body), picture);
    picture.commit();
  }
}

}  // namespace rubdyn
