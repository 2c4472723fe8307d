#include "campaign/plot_runner.h"

#include <fcntl.h>
#include <spawn.h>
#include <sys/wait.h>
#include <unistd.h>

#include <cstdlib>
#include <filesystem>

#include "campaign/plot_session.h"
#include "sim/share_dir.h"

extern char** environ;

namespace tacsim::app {
namespace fs = std::filesystem;

int RunProcess(const std::vector<std::string>& argv, bool quiet) {
  std::vector<char*> args;
  for (const std::string& arg : argv) args.push_back(const_cast<char*>(arg.c_str()));
  args.push_back(nullptr);
  posix_spawn_file_actions_t actions;
  posix_spawn_file_actions_init(&actions);
  if (quiet) {
    posix_spawn_file_actions_addopen(&actions, STDOUT_FILENO, "/dev/null", O_WRONLY, 0);
    posix_spawn_file_actions_addopen(&actions, STDERR_FILENO, "/dev/null", O_WRONLY, 0);
  }
  pid_t pid = 0;
  const int spawned = posix_spawnp(&pid, args[0], &actions, nullptr, args.data(), environ);
  posix_spawn_file_actions_destroy(&actions);
  if (spawned != 0) return -1;
  int status = 0;
  if (waitpid(pid, &status, 0) < 0) return -1;
  return WIFEXITED(status) ? WEXITSTATUS(status) : -1;
}

PlotRunner::PlotRunner(std::string python, std::string scripts_dir)
    : python_(std::move(python)), scripts_dir_(std::move(scripts_dir)) {
  if (python_.empty()) {
    const char* env = std::getenv("TACSIM_PYTHON");
    std::error_code error;
    // Debian's interpreter has python3-matplotlib; a pyenv/venv python3 on PATH may not
    python_ = env != nullptr && *env != '\0'          ? env
              : fs::exists("/usr/bin/python3", error) ? "/usr/bin/python3"
                                                      : "python3";
  }
  if (scripts_dir_.empty()) {
    const char* env = std::getenv("TACSIM_SCRIPTS_DIR");
    scripts_dir_ = env != nullptr && *env != '\0' ? env : sim::FindShareDir("scripts");
  }
}

bool PlotRunner::ScriptsFound() {
  std::error_code error;
  if (fs::exists(fs::path(scripts_dir_) / "plot_common.py", error)) return true;
  const std::string where =
      scripts_dir_.empty() ? "../share/tacsim/scripts beside the tacsim binary" : scripts_dir_;
  error_ = "plot scripts not found in " + where + " (set --scripts or TACSIM_SCRIPTS_DIR)";
  return false;
}

std::string PlotRunner::NoMatplotlibMessage() const {
  return python_ +
         " cannot import matplotlib and numpy (apt-get install python3-matplotlib python3-numpy)";
}

bool PlotRunner::Available() {
  if (available_ >= 0) return available_ == 1;
  available_ = 0;
  if (!ScriptsFound()) return false;
  const int status =
      RunProcess({python_, "-c", "import matplotlib, numpy; matplotlib.use('Agg')"}, true);
  if (status != 0) {
    error_ = status < 0 ? "cannot run " + python_ : NoMatplotlibMessage();
    return false;
  }
  available_ = 1;
  return true;
}

bool PlotRunner::RunAll(const std::vector<std::vector<std::string>>& commands,
                        RunAllOptions options) {
  if (commands.empty()) return true;
  PlotSession session;  // the same interpreter and protocol as the report's
  if (!session.Start(*this, options)) {
    error_ = session.error();
    return false;
  }
  for (const std::vector<std::string>& command : commands) session.Submit(command);
  if (session.Finish()) return true;
  error_ = session.error();
  return false;
}

}  // namespace tacsim::app
