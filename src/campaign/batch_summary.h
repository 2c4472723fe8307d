#pragma once
// The batch folder's summary.md, summary.csv and summary.json: the report's Table II layout
// (campaign/report_writer.h, called in this process, so batch and report share one loader), plus a
// "batch" section listing every run that failed, including those without metrics.json that the
// report cannot see. And the final table of `tacsim batch` / `tacsim merge` on stdout.

#include <ostream>
#include <string>
#include <vector>

#include "campaign/report_writer.h"
#include "campaign/run_outcome.h"

namespace tacsim::app {

/// What WriteBatchSummary did.
struct BatchSummary {
  bool ok = false;
  std::string error;        ///< why there is no summary, when !ok
  std::string figures_dir;  ///< where the PNGs are; empty when none were drawn
};

/// Writes the summary files into `batch_dir`; `outcomes` in plan order. With `figures`, also
/// the PNGs of paper Figs. 6-10 into `batch_dir`/plots, every run's figures and the report
/// pages (report.html), printing the drawing's progress to `progress` (null: quiet), through
/// `session` when it was started for BatchReportRequest (else one of its own). The report's
/// warnings go to `batch_dir`/report.log.
BatchSummary WriteBatchSummary(const std::string& batch_dir,
                               const std::vector<RunOutcome>& outcomes, bool figures,
                               std::ostream* progress = nullptr, PlotSession* session = nullptr);

/// The report request of WriteBatchSummary (without its batch section), for starting its
/// plotting session ahead (StartReportPlotting) with the same python, scripts and progress.
ReportRequest BatchReportRequest(const std::string& batch_dir, bool figures,
                                 std::ostream* progress);

/// Runs in `outcomes` that are not ok.
int CountFailed(const std::vector<RunOutcome>& outcomes);

/// The last lines of `tacsim batch` / `tacsim merge` (`who`): where the summary and the figures
/// are, or why there is none. Returns the exit status: 1 when the summary could not be written
/// or a run failed, else 0.
int PrintSummaryPaths(const std::string& who, const std::string& batch_dir,
                      const BatchSummary& summary, bool figures_asked,
                      const std::vector<RunOutcome>& outcomes);

/// One line per run: folder, status, wall time, yaw error mean, coverage, reason.
std::string OutcomeTable(const std::vector<RunOutcome>& outcomes);

}  // namespace tacsim::app
