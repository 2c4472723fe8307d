#include "campaign/batch_runner.h"

#include <fcntl.h>
#include <signal.h>
#include <sys/resource.h>
#include <sys/wait.h>
#include <unistd.h>
#ifdef __linux__
#include <sys/prctl.h>
#endif

#include <cerrno>
#include <chrono>
#include <cstring>
#include <filesystem>
#include <map>
#include <stdexcept>
#include <thread>

namespace tacsim::app {
namespace {

volatile sig_atomic_t interrupted = 0;

void OnInterrupt(int) { interrupted = 1; }

// installs the interrupt handlers for the lifetime of the pool, then restores the old ones
class InterruptGuard {
 public:
  InterruptGuard() {
    interrupted = 0;
    struct sigaction action {};
    action.sa_handler = OnInterrupt;
    sigemptyset(&action.sa_mask);
    sigaction(SIGINT, &action, &old_int_);
    sigaction(SIGTERM, &action, &old_term_);
  }
  ~InterruptGuard() {
    sigaction(SIGINT, &old_int_, nullptr);
    sigaction(SIGTERM, &old_term_, nullptr);
  }
  InterruptGuard(const InterruptGuard&) = delete;
  InterruptGuard& operator=(const InterruptGuard&) = delete;

 private:
  struct sigaction old_int_ {};
  struct sigaction old_term_ {};
};

using Clock = std::chrono::steady_clock;

struct Running {
  size_t index = 0;
  Clock::time_point start;
};

// in the child: only async-signal-safe calls until exec
[[noreturn]] void ExecChild(const std::vector<char*>& argv, const char* log_path, pid_t parent,
                            int inherit_fd) {
#ifdef __linux__
  // a batch killed with SIGKILL takes its runs with it
  prctl(PR_SET_PDEATHSIG, SIGTERM);
  if (getppid() != parent) _exit(126);
#else
  (void)parent;
#endif
  if (inherit_fd >= 0) fcntl(inherit_fd, F_SETFD, 0);
  const int in = open("/dev/null", O_RDONLY);
  if (in >= 0) dup2(in, 0);
  const int log = open(log_path, O_WRONLY | O_CREAT | O_TRUNC, 0644);
  if (log >= 0) {
    dup2(log, 1);
    dup2(log, 2);
  }
  execv(argv[0], argv.data());
  const char* message = "tacsim batch: cannot execute the run command\n";
  (void)!write(2, message, strlen(message));
  _exit(127);
}

pid_t Spawn(const ChildCommand& command) {
  std::vector<char*> argv;
  for (const std::string& arg : command.argv) argv.push_back(const_cast<char*>(arg.c_str()));
  argv.push_back(nullptr);
  const pid_t parent = getpid();
  const pid_t pid = fork();
  if (pid < 0) throw std::runtime_error(std::string("fork failed: ") + std::strerror(errno));
  if (pid == 0) ExecChild(argv, command.log_path.c_str(), parent, command.inherit_fd);
  return pid;
}

ChildResult ResultOf(int status, const struct rusage& usage, Clock::time_point start) {
  ChildResult result;
  if (WIFEXITED(status)) result.exit_code = WEXITSTATUS(status);
  if (WIFSIGNALED(status)) result.signal = WTERMSIG(status);
  result.wall_time_s = std::chrono::duration<double>(Clock::now() - start).count();
  result.cpu_time_s = usage.ru_utime.tv_sec + 1e-6 * usage.ru_utime.tv_usec +
                      usage.ru_stime.tv_sec + 1e-6 * usage.ru_stime.tv_usec;
  return result;
}

ChildResult LostChild(Clock::time_point start) {
  ChildResult result;  // exit_code -1, no signal
  result.wall_time_s = std::chrono::duration<double>(Clock::now() - start).count();
  return result;
}

}  // namespace

bool RunDynamicPool(int jobs, const std::function<PoolNext(ChildCommand*, size_t*)>& next,
                    const std::function<void(size_t)>& on_start,
                    const std::function<void(size_t, const ChildResult&)>& on_done,
                    const std::function<void()>& on_tail) {
  InterruptGuard guard;
  std::map<pid_t, Running> running;
  bool all_started = false;
  bool tail_told = !on_tail;
  while (!all_started || !running.empty()) {
    if (interrupted) {
      for (const auto& [pid, run] : running) kill(pid, SIGTERM);
      for (const auto& [pid, run] : running) {
        int status = 0;
        while (waitpid(pid, &status, 0) < 0 && errno == EINTR) {
        }
      }
      return false;
    }
    while (!all_started && static_cast<int>(running.size()) < jobs) {
      ChildCommand command;
      size_t id = 0;
      const PoolNext what = next(&command, &id);
      if (what == PoolNext::kDone) all_started = true;
      if (what != PoolNext::kStart) break;
      const pid_t pid = Spawn(command);
      running[pid] = {id, Clock::now()};
      on_start(id);
    }
    if (all_started && running.empty()) break;
    if (all_started && !tail_told && static_cast<int>(running.size()) < jobs) {
      tail_told = true;
      on_tail();
    }
    // reap what finished (only ours: what on_tail started is its owner's to wait for); poll so
    // that an interrupt is seen within a few ms
    bool reaped = false;
    for (auto it = running.begin(); it != running.end();) {
      int status = 0;
      struct rusage usage {};
      const pid_t got = wait4(it->first, &status, WNOHANG, &usage);
      if (got == 0 || (got < 0 && errno == EINTR)) {
        ++it;
        continue;
      }
      const Running run = it->second;
      it = running.erase(it);
      // got < 0: reaped elsewhere, its status is lost: a failure, never a success
      on_done(run.index, got > 0 ? ResultOf(status, usage, run.start) : LostChild(run.start));
      reaped = true;
    }
    if (!reaped) std::this_thread::sleep_for(std::chrono::milliseconds(10));
  }
  return !interrupted;
}

bool RunPool(const std::vector<ChildCommand>& commands, int jobs,
             const std::function<void(size_t)>& on_start,
             const std::function<void(size_t, const ChildResult&)>& on_done) {
  size_t next = 0;
  return RunDynamicPool(
      jobs,
      [&](ChildCommand* command, size_t* id) {
        if (next == commands.size()) return PoolNext::kDone;
        *command = commands[next];
        *id = next++;
        return PoolNext::kStart;
      },
      on_start, on_done);
}

ChildResult RunChild(const ChildCommand& command) {
  ChildResult result;
  RunPool(
      {command}, 1, [](size_t) {}, [&result](size_t, const ChildResult& r) { result = r; });
  return result;
}

std::string SelfExecutable() {
  std::error_code error;
  const std::filesystem::path path = std::filesystem::read_symlink("/proc/self/exe", error);
  if (error) throw std::runtime_error("cannot find the tacsim executable: " + error.message());
  return path.string();
}

}  // namespace tacsim::app
