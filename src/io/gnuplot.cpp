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

#include "io/detail/append_format.hpp"
#include "io/detail/atomic_file.hpp"

namespace rubdyn {
namespace {

// The text of a failed gnuplot's log, or how it ended if it said nothing.
std::string failure_text(const std::filesystem::path& log, int status) {
  std::ifstream in(log);
  std::stringstream message;
  message << in.rdbuf();
  std::string text = message.str();
  while (!text.empty() && std::isspace(static_cast<unsigned char>(text.back()))) text.pop_back();
  if (text.empty())
    text = WIFSIGNALED(status) ? fmt::format("killed by signal {}", WTERMSIG(status))
                               : fmt::format("exit code {}", WEXITSTATUS(status));
  return text;
}

}  // namespace

// One gnuplot process drawing several pictures. It is started directly (no shell: nothing of
// the input is ever a command line) on a script file; picture k is written to the inherited
// descriptor `first_descriptor + k` (/dev/fd/N: the script names no path of the user's), its
// messages to a log. A file, not a pipe, carries the script: a gnuplot that exits early must
// not kill rubdyn with SIGPIPE. Script, log and pictures are temporaries, removed unless the
// process succeeds.
struct PictureBatch::Process {
  std::vector<std::unique_ptr<TemporaryFile>> pictures;
  std::unique_ptr<TemporaryFile> script, log;
  pid_t pid = -1;

  // Starts gnuplot on `bodies[k]` (each with its terminal line) into `targets[k]`.
  Process(const std::vector<std::string>& terminals, const std::vector<std::string>& bodies,
          const std::vector<std::filesystem::path>& targets) {
    for (const auto& target : targets) pictures.push_back(std::make_unique<TemporaryFile>(target));
    std::filesystem::path script_name = targets.front(), log_name = targets.front();
    script_name += ".gp";
    log_name += ".log";
    script = std::make_unique<TemporaryFile>(script_name);
    log = std::make_unique<TemporaryFile>(log_name);
    // Above every descriptor that is open here, so that no duplication overwrites a source.
    int first = std::max(script->descriptor(), log->descriptor());
    for (const auto& p : pictures) first = std::max(first, p->descriptor());
    ++first;
    std::string text;
    for (std::size_t k = 0; k < bodies.size(); ++k)
      // `reset session` forgets the last picture's settings, variables and datablocks.
      text += fmt::format("reset session\n{}\nset output '/dev/fd/{}'\n{}\nunset output\n",
                          terminals[k], first + static_cast<int>(k), bodies[k]);
    script->write(text);
    posix_spawn_file_actions_t files;
    posix_spawn_file_actions_init(&files);
    struct Actions {
      posix_spawn_file_actions_t* a;
      ~Actions() { posix_spawn_file_actions_destroy(a); }
    } actions{&files};
    posix_spawn_file_actions_addopen(&files, STDIN_FILENO, "/dev/null", O_RDONLY, 0);
    posix_spawn_file_actions_adddup2(&files, log->descriptor(), STDOUT_FILENO);
    posix_spawn_file_actions_adddup2(&files, log->descriptor(), STDERR_FILENO);
    for (std::size_t k = 0; k < pictures.size(); ++k)
      posix_spawn_file_actions_adddup2(&files, pictures[k]->descriptor(),
                                       first + static_cast<int>(k));
    std::string program = "gnuplot", script_arg = script->path().string();
    char* argv[] = {program.data(), script_arg.data(), nullptr};
    const int spawned = posix_spawnp(&pid, "gnuplot", &files, nullptr, argv, environ);
    if (spawned == ENOENT)
      throw std::runtime_error("gnuplot is not installed (Debian package gnuplot-nox)");
    if (spawned != 0)
      throw std::runtime_error(fmt::format("cannot start gnuplot: {}", std::strerror(spawned)));
  }

  // Waits for gnuplot; returns its exit status.
  int wait() {
    int status = 0;
    while (waitpid(pid, &status, 0) < 0)
      if (errno != EINTR) {
        pid = -1;
        throw std::runtime_error("lost the gnuplot process");
      }
    pid = -1;
    return status;
  }

  ~Process() {
    if (pid > 0) {
      int status = 0;
      while (waitpid(pid, &status, 0) < 0 && errno == EINTR) {
      }
    }
  }
};

PictureBatch::PictureBatch() = default;
PictureBatch::~PictureBatch() = default;

void PictureBatch::add(std::string body, std::filesystem::path base, int width, int height,
                       PictureStyle style) {
  if (!processes_.empty()) throw std::logic_error("PictureBatch::add after start");
  pictures_.push_back({std::move(body), std::move(base), width, height, style});
}

void PictureBatch::start() {
  if (!processes_.empty()) throw std::logic_error("PictureBatch::start twice");
  // PNGs in one process, SVGs in another, side by side. pngcairo's start (its fonts) costs
  // about as much as a picture, once per process.
  for (const bool svg : {false, true}) {
    std::vector<std::string> terminals, bodies;
    std::vector<std::filesystem::path> targets;
    for (const Picture& p : pictures_) {
      if (svg && !p.style.svg) continue;
      const int width = static_cast<int>(std::lround(p.width * p.style.scale));
      const int height = static_cast<int>(std::lround(p.height * p.style.scale));
      terminals.push_back(
          svg ? fmt::format("set terminal svg size {},{} enhanced font 'DejaVu Sans,11' "
                            "background 'white'",
                            width, height)
              : fmt::format("set terminal pngcairo size {},{} enhanced font 'DejaVu Sans,11'",
                            width, height));
      bodies.push_back(p.body);
      std::filesystem::path file = p.base;
      file += svg ? ".svg" : ".png";
      targets.push_back(std::move(file));
    }
    if (!targets.empty())
      processes_.push_back(std::make_unique<Process>(terminals, bodies, targets));
  }
}

void PictureBatch::finish() {
  if (processes_.empty() && !pictures_.empty()) start();
  std::string failure;
  for (const auto& process : processes_) {
    const int status = process->wait();
    if (WIFEXITED(status) && WEXITSTATUS(status) == 0) {
      for (const auto& picture : process->pictures) picture->commit();
    } else if (failure.empty()) {
      std::string names;
      for (const auto& picture : process->pictures)
        names += (names.empty() ? "" : ", ") + picture->target().string();
      failure = fmt::format("gnuplot failed on {}: {}", names,
                            failure_text(process->log->path(), status));
    }
  }
  processes_.clear();
  pictures_.clear();
  if (!failure.empty()) throw std::runtime_error(failure);
}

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
      append_format(out, "{}{:.10g}", i ? " " : "", row[i]);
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
  PictureBatch batch;
  batch.add(body, base, width, height, style);
  batch.finish();
}

}  // namespace rubdyn
