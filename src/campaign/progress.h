#pragma once
// The progress line of `tacsim batch` on stderr: runs done/failed/total and the ETA, redrawn in
// place on a terminal, one plain line per finished run otherwise (logs, CI, Slurm).

#include <chrono>
#include <ostream>
#include <string>

#include "campaign/run_outcome.h"

namespace tacsim::app {

class Progress {
 public:
  /// `total` runs to do with `jobs` workers; `quiet` prints nothing; `who` prefixes each line.
  Progress(int total, int jobs, bool quiet, std::ostream* out, std::string who = "tacsim batch");

  void Started(const std::string& dir);
  void Finished(const RunOutcome& outcome);
  /// A run another runner on the folder finished meanwhile (counted as done, marked as such).
  void FinishedElsewhere(const RunOutcome& outcome);
  /// A message line between the progress lines.
  void Note(const std::string& text);
  /// Ends the in-place line.
  void Close();

 private:
  void Done(const RunOutcome& outcome, const std::string& note);
  std::string Counts() const;
  std::string Eta() const;

  std::string who_;
  int total_ = 0;
  int jobs_ = 1;
  bool quiet_ = false;
  bool tty_ = false;
  std::ostream* out_ = nullptr;
  int running_ = 0, done_ = 0, failed_ = 0;
  std::chrono::steady_clock::time_point start_;
};

/// "1:05" / "42 s".
std::string FormatDuration(double seconds);

}  // namespace tacsim::app
