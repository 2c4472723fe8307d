#pragma once
// The batch folder's summary.md, summary.csv and summary.json: the report library's Table II
// layout (written by `tacsim report --no-plots`, so batch and report share one loader), plus a
// "batch" section listing every run that failed, including those without metrics.json that the
// report cannot see. And the final table of `tacsim batch` / `tacsim merge` on stdout.

#include <string>
#include <vector>

#include "app/run_outcome.h"

namespace tacsim::app {

/// Writes the summary files into `batch_dir`; `outcomes` in plan order. `exe` is the tacsim
/// binary. Returns false and fills `error` when the report could not be written.
bool WriteBatchSummary(const std::string& batch_dir, const std::vector<RunOutcome>& outcomes,
                       const std::string& exe, std::string* error);

/// One line per run: folder, status, wall time, yaw error mean, coverage, reason.
std::string OutcomeTable(const std::vector<RunOutcome>& outcomes);

}  // namespace tacsim::app
