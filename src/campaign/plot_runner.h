#pragma once
// Runs the report's plotting scripts (scripts/plot_*.py, Debian's python3-matplotlib) as child
// processes. Plots are optional: when python or matplotlib is missing the report still writes its
// tables and prints a warning.

#include <string>
#include <vector>

namespace tacsim::app {

class PlotRunner {
 public:
  /// `python` and `scripts_dir` empty: $TACSIM_PYTHON, else /usr/bin/python3 when it exists, else
  /// python3 on PATH; $TACSIM_SCRIPTS_DIR, else share/tacsim/scripts next to the
  /// binary (sim::FindShareDir).
  PlotRunner(std::string python, std::string scripts_dir);

  /// Checks once that python imports matplotlib and numpy and that the scripts exist; false (and
  /// the reason in error()) otherwise.
  bool Available();
  const std::string& error() const { return error_; }
  /// Only the scripts' check of Available(), without starting python; false (reason in
  /// error()) when scripts_dir has no plot scripts.
  bool ScriptsFound();
  /// What Available() says of a python without matplotlib or numpy.
  std::string NoMatplotlibMessage() const;

  struct RunAllOptions {
    int jobs = 1;           ///< processes plot_report.py forks to draw (0: one per core)
    bool progress = false;  ///< plot_report.py prints its progress on stderr
  };

  /// Draws every command {script, args...} in one plotting session (PlotSession: one
  /// plot_report.py, the report pages, report_html.py, after the figures); false (reason in
  /// error()) when any failed or python cannot draw.
  bool RunAll(const std::vector<std::vector<std::string>>& commands, RunAllOptions options);
  bool RunAll(const std::vector<std::vector<std::string>>& commands) {
    return RunAll(commands, RunAllOptions{});
  }

  const std::string& python() const { return python_; }
  const std::string& scripts_dir() const { return scripts_dir_; }

 private:
  std::string python_;
  std::string scripts_dir_;
  std::string error_;
  int available_ = -1;  ///< -1 unknown, 0 no, 1 yes
};

/// Runs `argv` (argv[0] looked up on PATH) and waits; its exit status, or -1 when it could not
/// start or was killed.
int RunProcess(const std::vector<std::string>& argv, bool quiet);

}  // namespace tacsim::app
