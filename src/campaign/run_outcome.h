#pragma once
// How one run of a batch ended, read from its folder: metrics.json (complete: ok or failed with
// the simulator's reason) or run_failure.json (the process crashed or exited without
// metrics.json; written by the batch, never a fake metrics.json).

#include <optional>
#include <string>

#include "campaign/batch_plan.h"
#include "campaign/batch_runner.h"
#include "metrics/mission_outcomes.h"

namespace tacsim::app {

struct RunOutcome {
  std::string dir;
  bool complete = false;   ///< metrics.json present
  bool ok = false;         ///< complete with status ok
  bool skipped = false;    ///< complete before this invocation
  bool elsewhere = false;  ///< run by another runner on the same folder during this invocation
  std::string status;      ///< metrics.json status, or "crashed" / "no_metrics"
  std::string reason;      ///< why it is not ok
  /// metrics.json mission_outcome ("completed", "recovery_failed", ...); "" when not recorded
  std::string mission_outcome;
  double wall_time_s = 0.0;
  double cpu_time_s = 0.0;
  std::optional<double> yaw_error_mean_deg;
  std::optional<double> coverage_pct;

  /// The simulation ran and its mission completed (or the folder predates mission_outcome).
  bool MissionCompleted() const {
    return ok && (mission_outcome.empty() || mission_outcome == metrics::kCompletedOutcome);
  }
};

/// True when `run_dir` holds metrics.json (a complete run).
bool RunComplete(const std::string& run_dir);

/// The outcome of a complete run folder (metrics.json). Throws InputError on a malformed file.
RunOutcome ReadCompleteRun(const std::string& run_dir);

/// The outcome recorded in run_failure.json; nullopt when there is none.
std::optional<RunOutcome> ReadFailureRecord(const std::string& run_dir);

/// The outcome of a run the batch just ran: metrics.json when it is there, else writes
/// run_failure.json (reason, exit status or signal, the end of the run's log).
RunOutcome FinishRun(const PlannedRun& run, const std::string& run_dir, const std::string& log_path,
                     const ChildResult& child);

}  // namespace tacsim::app
