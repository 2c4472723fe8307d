#pragma once
// The batch folder's summary.md, summary.csv and summary.json: the report's Table II layout
// (app/report_writer.h, called in this process, so batch and report share one loader), plus a
// "batch" section listing every run that failed, including those without metrics.json that the
// report cannot see. And the final table of `tacsim batch` / `tacsim merge` on stdout.

#include <string>
#include <vector>

#include "app/run_outcome.h"

namespace tacsim::app {

/// Writes the summary files into `batch_dir`; `outcomes` in plan order. With `figures`, also
/// the PNGs of paper Figs. 6-10 into `batch_dir`/plots (their folder in `*figures_dir`, empty
/// when they could not be drawn). The report's warnings go to `batch_dir`/report.log. Returns
/// false and fills `error` when the report could not be written.
bool WriteBatchSummary(const std::string& batch_dir, const std::vector<RunOutcome>& outcomes,
                       bool figures, std::string* error, std::string* figures_dir = nullptr);

/// One line per run: folder, status, wall time, yaw error mean, coverage, reason.
std::string OutcomeTable(const std::vector<RunOutcome>& outcomes);

}  // namespace tacsim::app
