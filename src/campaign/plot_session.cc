#include "campaign/plot_session.h"

#include <fcntl.h>
#include <spawn.h>
#include <sys/wait.h>
#include <unistd.h>

#include <cerrno>
#include <csignal>
#include <cstring>
#include <filesystem>
#include <nlohmann/json.hpp>

extern char** environ;

namespace tacsim::app {
namespace fs = std::filesystem;

PlotSession::~PlotSession() {
  if (started()) Finish();
}

bool PlotSession::Start(PlotRunner& runner, PlotRunner::RunAllOptions options) {
  std::error_code exists_error;
  const fs::path script = fs::path(runner.scripts_dir()) / "plot_report.py";
  if (!runner.ScriptsFound() || !fs::exists(script, exists_error)) {
    error_ = runner.error().empty() ? script.string() + " not found" : runner.error();
    unavailable_ = true;
    return false;
  }
  no_matplotlib_ = runner.NoMatplotlibMessage();
  script_ = script.string();
  python_ = runner.python();
  // an interpreter that died must show up as a failed figure, not kill tacsim with SIGPIPE
  std::signal(SIGPIPE, SIG_IGN);
  int fds[2], ready[2];
  // no later child (a run, ffmpeg) may hold the pipes open
  if (pipe2(fds, O_CLOEXEC) != 0 || pipe2(ready, O_CLOEXEC) != 0) {
    error_ =
        std::string("cannot create a pipe to the plotting interpreter: ") + std::strerror(errno);
    return false;
  }
  constexpr int kReadyFd = 3;
  std::vector<std::string> argv = {
      runner.python(), script.string(),          "-j",     std::to_string(options.jobs),
      "--ready-fd",    std::to_string(kReadyFd), "--stdin"};
  if (options.progress) argv.push_back("--progress");
  std::vector<char*> args;
  for (std::string& arg : argv) args.push_back(arg.data());
  args.push_back(nullptr);
  posix_spawn_file_actions_t actions;
  posix_spawn_file_actions_init(&actions);
  posix_spawn_file_actions_adddup2(&actions, fds[0], STDIN_FILENO);
  posix_spawn_file_actions_adddup2(&actions, ready[1], kReadyFd);  // dup2 clears CLOEXEC
  pid_t pid = -1;
  const int spawned = posix_spawnp(&pid, args[0], &actions, nullptr, args.data(), environ);
  posix_spawn_file_actions_destroy(&actions);
  close(fds[0]);
  close(ready[1]);
  if (spawned != 0) {
    close(fds[1]);
    close(ready[0]);
    error_ = "cannot run " + runner.python() + ": " + std::strerror(spawned);
    unavailable_ = true;
    return false;
  }
  pid_ = pid;
  input_ = fds[1];
  ready_ = ready[0];
  return true;
}

void PlotSession::Submit(const std::vector<std::string>& command) {
  if (!started() || write_failed_) return;
  const std::string line = nlohmann::json(command).dump() + "\n";
  size_t written = 0;
  while (written < line.size()) {
    const ssize_t n = write(input_, line.data() + written, line.size() - written);
    if (n < 0 && errno == EINTR) continue;
    if (n <= 0) {  // the interpreter is gone; Finish says how it ended
      write_failed_ = true;
      return;
    }
    written += static_cast<size_t>(n);
  }
}

bool PlotSession::Finish() {
  if (!started()) return error_.empty();
  close(input_);
  input_ = -1;
  int status = 0;
  pid_t waited = 0;
  do {
    waited = waitpid(pid_, &status, 0);
  } while (waited < 0 && errno == EINTR);
  pid_ = -1;
  char said[8] = {};
  ssize_t n = 0;
  do {  // the interpreter has exited: what it wrote is there, or the end of the pipe
    n = read(ready_, said, sizeof(said) - 1);
  } while (n < 0 && errno == EINTR);
  close(ready_);
  ready_ = -1;
  if (n <= 0 || std::strncmp(said, "ready", 5) != 0) {
    const bool exited = waited >= 0 && WIFEXITED(status);
    // 3: plot_report.py's own "cannot import matplotlib and numpy"
    error_ = exited && WEXITSTATUS(status) == 3
                 ? no_matplotlib_
                 : python_ + " did not run " + script_ + " (exit status " +
                       (exited ? std::to_string(WEXITSTATUS(status)) : std::string("none")) + ")";
    unavailable_ = true;
    return false;
  }
  if (waited < 0 || !WIFEXITED(status)) {
    error_ = "plot_report.py died (the figures it had not drawn are missing)";
    return false;
  }
  if (WEXITSTATUS(status) != 0) {
    error_ = "plot_report.py failed (exit status " + std::to_string(WEXITSTATUS(status)) +
             "; the figures it names on stderr are missing)";
    return false;
  }
  if (write_failed_) {
    error_ = "plot_report.py stopped reading its figures (some are missing)";
    return false;
  }
  return true;
}

}  // namespace tacsim::app
