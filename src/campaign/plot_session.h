#pragma once
// One plotting interpreter (scripts/plot_report.py --stdin) that draws figures as they are handed
// to it: the report starts it before its tables and calibrations and hands it the runs' figures
// first, so the drawing overlaps the rest of the report instead of waiting for it.

#include <sys/types.h>

#include <string>
#include <vector>

#include "campaign/plot_runner.h"

namespace tacsim::app {

class PlotSession {
 public:
  PlotSession() = default;
  /// Finishes a session still open (waits for what was handed over).
  ~PlotSession();
  PlotSession(const PlotSession&) = delete;
  PlotSession& operator=(const PlotSession&) = delete;

  /// Starts `python plot_report.py -j N [--progress] --stdin` of `runner` at once (python's
  /// imports overlap what the caller does next; a python without matplotlib shows at Finish);
  /// false (reason in error()) when the scripts or python are missing.
  bool Start(PlotRunner& runner, PlotRunner::RunAllOptions options);
  bool started() const { return pid_ > 0; }

  /// Hands one figure {script, args...} over; it is drawn while the caller goes on. The pages
  /// (report_html.py) are drawn after every other figure, at Finish.
  void Submit(const std::vector<std::string>& command);

  /// Ends the input and waits; false (reason in error()) when any figure failed or the
  /// interpreter died.
  bool Finish();
  const std::string& error() const { return error_; }
  /// After a false Start or Finish: nothing was drawn because python, its matplotlib or the
  /// scripts are missing (a "plots skipped" case, not a failed figure).
  bool unavailable() const { return unavailable_; }

 private:
  pid_t pid_ = -1;
  int input_ = -1;  ///< the write end of the interpreter's stdin
  int ready_ = -1;  ///< the read end of its --ready-fd: "ready" once matplotlib is imported
  bool write_failed_ = false;
  bool unavailable_ = false;
  std::string python_, script_;  ///< the interpreter and plot_report.py's path
  std::string no_matplotlib_;    ///< the runner's message for a python without matplotlib
  std::string error_;
};

}  // namespace tacsim::app
