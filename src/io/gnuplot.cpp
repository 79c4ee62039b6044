#include "io/detail/gnuplot.hpp"

#include <fcntl.h>
#include <fmt/format.h>
#include <spawn.h>
#include <sys/socket.h>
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
#include <system_error>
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
// the input is ever a command line), its messages going to a log; script, log and pictures are
// temporaries, removed unless the process succeeds. Two ways:
// - on a script file written first, picture k going to the inherited descriptor
//   `first_descriptor + k` (/dev/fd/N: the script names no path of the user's). A file, not a
//   pipe, carries the script: a gnuplot that exits early must not kill rubdyn with SIGPIPE;
// - opened early in the pictures' folder, reading commands from a socket (sent with
//   MSG_NOSIGNAL: a gnuplot gone is an error, not a signal): it starts and loads its fonts
//   while the run computes, and later loads the script, which names its outputs by the
//   temporaries' own file names (rubdyn's, in that folder).
struct PictureBatch::Process {
  std::vector<std::unique_ptr<TemporaryFile>> pictures;
  std::unique_ptr<TemporaryFile> script, log;
  pid_t pid = -1;
  int commands = -1;  // an opened process's socket

  ~Process() {
    close_commands();
    if (pid > 0) {
      int status = 0;
      while (waitpid(pid, &status, 0) < 0 && errno == EINTR) {
      }
    }
  }

  // Starts gnuplot with `argument` (a script, or none: commands on stdin from `input`), in
  // `folder` if given, with the descriptor pairs (from, to) of `duplicates`.
  void spawn(const std::string& argument, int input, const std::filesystem::path& folder,
             const std::vector<std::pair<int, int>>& duplicates) {
    posix_spawn_file_actions_t files;
    posix_spawn_file_actions_init(&files);
    struct Actions {
      posix_spawn_file_actions_t* a;
      ~Actions() { posix_spawn_file_actions_destroy(a); }
    } actions{&files};
    if (input >= 0)
      posix_spawn_file_actions_adddup2(&files, input, STDIN_FILENO);
    else
      posix_spawn_file_actions_addopen(&files, STDIN_FILENO, "/dev/null", O_RDONLY, 0);
    posix_spawn_file_actions_adddup2(&files, log->descriptor(), STDOUT_FILENO);
    posix_spawn_file_actions_adddup2(&files, log->descriptor(), STDERR_FILENO);
    for (const auto& [from, to] : duplicates) posix_spawn_file_actions_adddup2(&files, from, to);
    if (!folder.empty()) posix_spawn_file_actions_addchdir_np(&files, folder.c_str());
    // An opened gnuplot waits through the run in a process group of its own: a Ctrl-C at the
    // terminal interrupts the run, which then writes what it computed, pictures included, and
    // must not kill the gnuplot that draws them. (If rubdyn dies, its socket closes: gnuplot
    // reads the end of its input and ends too.)
    posix_spawnattr_t attributes;
    posix_spawnattr_init(&attributes);
    struct Attributes {
      posix_spawnattr_t* a;
      ~Attributes() { posix_spawnattr_destroy(a); }
    } attributes_owner{&attributes};
    if (input >= 0) {
      posix_spawnattr_setflags(&attributes, POSIX_SPAWN_SETPGROUP);
      posix_spawnattr_setpgroup(&attributes, 0);
    }
    std::string program = "gnuplot", arg = argument;
    char* with_argument[] = {program.data(), arg.data(), nullptr};
    char* without[] = {program.data(), nullptr};
    const int spawned = posix_spawnp(&pid, "gnuplot", &files, &attributes,
                                     argument.empty() ? without : with_argument, environ);
    if (spawned != 0) pid = -1;
    if (spawned == ENOENT)
      throw std::runtime_error("gnuplot is not installed (Debian package gnuplot-nox)");
    if (spawned != 0)
      throw std::runtime_error(fmt::format("cannot start gnuplot: {}", std::strerror(spawned)));
  }

  // The script of `bodies[k]` (each with its terminal line) into the files `outputs[k]`
  // (quoted).
  static std::string script_text(const std::vector<std::string>& terminals,
                                 const std::vector<std::string>& bodies,
                                 const std::vector<std::string>& outputs) {
    std::string text;
    for (std::size_t k = 0; k < bodies.size(); ++k)
      // `reset session` forgets the last picture's settings, variables and datablocks.
      text += fmt::format("reset session\n{}\nset output {}\n{}\nunset output\n", terminals[k],
                          outputs[k], bodies[k]);
    return text;
  }

  // Starts gnuplot on `bodies[k]` into `targets[k]`, on a script file.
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
    std::vector<std::string> outputs;
    std::vector<std::pair<int, int>> duplicates;
    for (std::size_t k = 0; k < pictures.size(); ++k) {
      outputs.push_back(fmt::format("'/dev/fd/{}'", first + static_cast<int>(k)));
      duplicates.emplace_back(pictures[k]->descriptor(), first + static_cast<int>(k));
    }
    script->write(script_text(terminals, bodies, outputs));
    spawn(script->path().string(), -1, {}, duplicates);
  }

  // Starts gnuplot in `folder`, reading commands, and sends it `warm_up`.
  Process(const std::filesystem::path& folder, const std::string& name,
          const std::string& warm_up) {
    log = std::make_unique<TemporaryFile>(folder / (name + ".log"));
    int ends[2];
    if (::socketpair(AF_UNIX, SOCK_STREAM | SOCK_CLOEXEC, 0, ends) != 0)
      throw std::runtime_error(fmt::format("cannot start gnuplot: {}", std::strerror(errno)));
    commands = ends[0];
    try {
      spawn("", ends[1], folder, {});
    } catch (...) {
      ::close(ends[1]);
      throw;
    }
    ::close(ends[1]);
    send(warm_up);
  }

  // Sends commands to an opened process. One that has gone is not an error here: its exit
  // status and log report it when it is waited for.
  void send(std::string_view text) {
    while (!text.empty() && commands >= 0) {
      const ssize_t n = ::send(commands, text.data(), text.size(), MSG_NOSIGNAL);
      if (n < 0 && errno == EINTR) continue;
      if (n < 0) return;
      text.remove_prefix(static_cast<std::size_t>(n));
    }
  }

  // An opened process draws `bodies[k]` into `targets[k]` (all in its folder), then ends.
  void draw(const std::filesystem::path& folder, const std::string& name,
            const std::vector<std::string>& terminals, const std::vector<std::string>& bodies,
            const std::vector<std::filesystem::path>& targets) {
    std::vector<std::string> outputs;
    for (const auto& target : targets) {
      // The same folder however it is spelt ("out/" and "out", a relative and an absolute path).
      std::error_code ec;
      if (!std::filesystem::equivalent(target.parent_path(), folder, ec))
        throw std::logic_error(
            fmt::format("PictureBatch: {} is outside the folder {} it was opened in",
                        target.string(), folder.string()));
      pictures.push_back(std::make_unique<TemporaryFile>(target));
      outputs.push_back(gnuplot_quote(pictures.back()->path().filename().string()));
    }
    script = std::make_unique<TemporaryFile>(folder / (name + ".gp"));
    script->write(script_text(terminals, bodies, outputs));
    send(fmt::format("load {}\n", gnuplot_quote(script->path().filename().string())));
    close_commands();  // the end of its input: gnuplot ends after the script
  }

  void close_commands() {
    if (commands < 0) return;
    ::close(commands);
    commands = -1;
  }

  // Waits for gnuplot; returns its exit status.
  int wait() {
    close_commands();
    int status = 0;
    while (waitpid(pid, &status, 0) < 0)
      if (errno != EINTR) {
        pid = -1;
        throw std::runtime_error("lost the gnuplot process");
      }
    pid = -1;
    return status;
  }
};

PictureBatch::PictureBatch() = default;
PictureBatch::~PictureBatch() = default;

void PictureBatch::add(std::string body, std::filesystem::path base, int width, int height,
                       PictureStyle style) {
  if (started_) throw std::logic_error("PictureBatch::add after start");
  pictures_.push_back({std::move(body), std::move(base), width, height, style});
}

void PictureBatch::open(const std::filesystem::path& dir) {
  if (started_ || !processes_.empty()) throw std::logic_error("PictureBatch::open twice");
  folder_ = dir;
  try {
    // pngcairo's start (its fonts) is what takes time: it is made to draw once, to nowhere.
    processes_.push_back(std::make_unique<Process>(
        dir, "gnuplot-png",
        "set terminal pngcairo size 64,64 enhanced font 'DejaVu Sans,11'\nset output "
        "'/dev/null'\nunset key\nplot 0\nunset output\n"));
    processes_.push_back(std::make_unique<Process>(dir, "gnuplot-svg", ""));
  } catch (const std::exception& e) {
    open_error_ = e.what();  // reported by start, as a batch not opened would
    processes_.clear();
  }
}

void PictureBatch::start() {
  if (started_) throw std::logic_error("PictureBatch::start twice");
  started_ = true;
  if (!open_error_.empty()) throw std::runtime_error(open_error_);
  const bool opened = !processes_.empty();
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
    if (opened) {
      Process& process = *processes_[svg ? 1 : 0];
      if (targets.empty())
        process.close_commands();
      else
        process.draw(folder_, svg ? "gnuplot-svg" : "gnuplot-png", terminals, bodies, targets);
    } else if (!targets.empty()) {
      processes_.push_back(std::make_unique<Process>(terminals, bodies, targets));
    }
  }
}

void PictureBatch::finish() {
  if (!started_) start();
  std::string failure;
  for (const auto& process : processes_) {
    const int status = process->wait();
    if (WIFEXITED(status) && WEXITSTATUS(status) == 0) {
      for (const auto& picture : process->pictures) picture->commit();
    } else if (failure.empty()) {
      std::string names;
      for (const auto& picture : process->pictures)
        names += (names.empty() ? "" : ", ") + picture->target().string();
      failure = fmt::format("gnuplot failed on {}: {}", names.empty() ? "its start" : names,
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
