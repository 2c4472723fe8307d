#pragma once
// A pool of child processes (POSIX fork/exec + wait4): each command runs as its own process with
// stdout and stderr in its log file, so a crash or a divergence fails that command alone. No
// threads. SIGINT/SIGTERM to the parent stop the pool: running children are terminated and the
// commands not yet started are left alone.

#include <functional>
#include <string>
#include <vector>

namespace tacsim::app {

struct ChildCommand {
  std::vector<std::string> argv;  ///< argv[0] is the executable path
  std::string log_path;           ///< stdout and stderr of the child (truncated)
  int inherit_fd = -1;            ///< a close-on-exec descriptor the child keeps open (a claim)
};

struct ChildResult {
  int exit_code = -1;  ///< exit status, -1 when killed by a signal
  int signal = 0;      ///< terminating signal, 0 when it exited
  double wall_time_s = 0.0;
  double cpu_time_s = 0.0;  ///< user + system time of the child
};

/// Runs `commands` with at most `jobs` at a time, in order. `on_start(i)` and `on_done(i, result)`
/// run in the parent. Returns false when interrupted by SIGINT or SIGTERM; the interrupted
/// children get no on_done.
bool RunPool(const std::vector<ChildCommand>& commands, int jobs,
             const std::function<void(size_t)>& on_start,
             const std::function<void(size_t, const ChildResult&)>& on_done);

/// What a dynamic pool does when a worker is free: start a command, wait (ask again after a few
/// milliseconds; nothing to start now) or stop asking (every command has been started).
enum class PoolNext { kStart, kWait, kDone };

/// RunPool with the commands made on demand: `next(&command, &id)` fills the command to start
/// and an id that on_start / on_done get back. `on_tail`, when set, runs once, as soon as every
/// command has been started and a worker is free (what follows the pool may start on that
/// core). Only the pool's own children are reaped. Returns false when interrupted.
bool RunDynamicPool(int jobs, const std::function<PoolNext(ChildCommand*, size_t*)>& next,
                    const std::function<void(size_t)>& on_start,
                    const std::function<void(size_t, const ChildResult&)>& on_done,
                    const std::function<void()>& on_tail = {});

/// Runs one command to completion (same as a pool of one).
ChildResult RunChild(const ChildCommand& command);

/// The path of the running executable (/proc/self/exe).
std::string SelfExecutable();

}  // namespace tacsim::app
