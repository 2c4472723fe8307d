#pragma once
// The report of a batch or run folder: reads every run folder, scores the runs, fits the
// calibrated variant, writes summary.md/csv/json (paper Table II layout) and the figures of
// paper Figs. 6-10 (plot data always, PNGs through scripts/plot_*.py when asked), with the PNGs
// the figures of every run (scripts/plot_run.py) and the report.html pages
// (scripts/report_html.py), all in one plotting process. Shared by
// `tacsim report` and the batch summary of `tacsim batch` / `tacsim merge`, which call it in
// their own process.

#include <functional>
#include <iostream>
#include <nlohmann/json.hpp>
#include <ostream>
#include <string>

#include "metrics/calibration.h"

namespace tacsim::app {

class PlotSession;

struct ReportRequest {
  std::string dir;      ///< batch folder (of run folders) or one run folder
  std::string out_dir;  ///< empty: `dir`
  bool plots = true;    ///< PNGs of the figures (the plot data is written either way)
  bool calibration = true;
  int median_window = 3;    ///< of the calibrated variant (the paper's)
  std::string plot_run;     ///< run folder name of Figs. 9 and 10; empty: the first scored run
  std::string python;       ///< empty: PlotRunner's default
  std::string scripts_dir;  ///< empty: PlotRunner's default
  /// plotting processes of the figures (0: one per core)
  int plot_jobs = 0;
  /// where the drawing's progress goes (the figures of a campaign take seconds); null: nowhere
  std::ostream* progress = &std::cerr;
  /// called with summary.md and summary.json before they are written (the batch adds its
  /// section), so the report pages, drawn afterwards, read the final files
  std::function<void(std::string* markdown, nlohmann::ordered_json* json)> amend;
  /// a plotting session started for this request before the report (StartReportPlotting: the
  /// batch starts it while its last runs fly); null or not started: the report starts its own
  PlotSession* session = nullptr;
};

struct ReportResult {
  size_t runs = 0;
  size_t scored = 0;
  size_t scenarios = 0;
  bool calibrated = false;
  metrics::CalibrationResult fit;  ///< when calibrated
  std::string summary_md_path;
  std::string markdown;         ///< summary.md as written
  nlohmann::ordered_json json;  ///< summary.json as written
  std::string figures_dir;      ///< where the PNGs are; empty when none were drawn
};

/// Starts `session` as the report would for `request` (its python, scripts, plotting processes
/// and progress), so that its imports are done before the report begins; false, with nothing
/// started, when python or the scripts are missing (the report then says so). No-op without
/// request.plots.
bool StartReportPlotting(const ReportRequest& request, PlotSession* session);

/// Writes the report; warnings (runs without scenario.yaml, no calibrated variant, plots
/// skipped) go to `warnings`, one line each, prefixed with `who`.
/// @throws InputError (run_inputs.h) when the folder or a run folder cannot be read (exit 2),
///         OutputError (run_folder.h) when the results cannot be written (exit 1).
ReportResult WriteReport(const ReportRequest& request, std::ostream& warnings,
                         const std::string& who = "tacsim report");

}  // namespace tacsim::app
