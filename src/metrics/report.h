#pragma once
// The batch report (docs/run-folder.md, paper Table II): per scenario N, yaw error
// mean/min/max/std across runs of the per-run means, mean coverage, and the on/off-track
// percentiles per segment length pooled over the runs (as flown and calibrated), beside the
// paper's values where the scenario reproduces a paper set.

#include <nlohmann/json.hpp>
#include <string>
#include <vector>

#include "metrics/calibration.h"
#include "metrics/run_metrics.h"
#include "metrics/statistics.h"
#include "metrics/track_errors.h"

namespace tacsim::metrics {

/// One row of the paper's Table II.
struct PaperSetRow {
  std::string set;         ///< "set1" .. "set5", "total"
  std::string path_shape;  ///< e.g. "Line (0 deg)"
  int n = 0;
  double yaw_mean_deg = 0.0, yaw_min_deg = 0.0, yaw_max_deg = 0.0, yaw_std_deg = 0.0;
  double coverage_pct = 0.0;
};

/// Table II (P:248-258): sets 1-5 and the total row.
const std::vector<PaperSetRow>& PaperTableII();
/// The row of `set` ("set1".."set5", "total"), or nullptr.
const PaperSetRow* FindPaperSet(const std::string& set);

/// One run folder of the batch.
struct ReportRun {
  std::string dir;
  std::string name;       ///< scenario name (the grouping key)
  std::string paper_set;  ///< "" unless the scenario reproduces a Table II set
  int64_t seed = 0;
  bool scored = false;  ///< status ok and contact made
  std::string failure;  ///< why it is not scored
  /// metrics.json mission_outcome ("completed", "approach_timeout", ...); "" = not recorded
  std::string mission_outcome;
  double coverage_pct_recorded = -1.0;  ///< metrics.json coverage_pct, -1 when absent
  double yaw_error_mean_deg = 0.0;      ///< per-run mean over the contact phase (metrics.json)
  double coverage_pct = 0.0;
  std::vector<SegmentError> segments_raw;         ///< as flown
  std::vector<SegmentError> segments_calibrated;  ///< re-estimated with the calibration
  /// re-estimated with the calibration fitted on functional windows (the functional variant
  /// pools only its segments marked functional)
  std::vector<SegmentError> segments_calibrated_functional;
  /// as flown, scored against the simulation's contact-point truth (TruthSource::kPhysical)
  std::vector<SegmentError> segments_raw_physical;
  /// re-estimated with the calibration fitted against the contact-point truth, scored against it
  std::vector<SegmentError> segments_calibrated_physical;
  /// metrics.json slip_detection (runs with estimator.fusion = dual_ball only)
  bool has_slip_detection = false;
  SlipDetectionScore slip_detection;
};

/// Table II row of a scenario (or of the whole batch).
struct GroupSummary {
  std::string name;
  std::string paper_set;
  int runs = 0;                     ///< run folders
  int n = 0;                        ///< scored runs (N)
  std::vector<std::string> failed;  ///< "dir: reason" of the runs not scored
  int completed = 0;                ///< runs with mission_outcome "completed"
  /// run count per mission outcome, in order of first appearance ("unknown" when not recorded)
  std::vector<std::pair<std::string, int>> outcomes;
  Stats yaw_error_deg;  ///< across the scored runs' per-run means
  double coverage_mean_pct = 0.0;
  std::vector<TrackErrorSummary> raw;         ///< pooled per segment length, as flown
  std::vector<TrackErrorSummary> calibrated;  ///< empty without a calibration
  /// the same over the segments where the odometry was functional (coverage windows) only
  std::vector<TrackErrorSummary> raw_functional;
  std::vector<TrackErrorSummary> calibrated_functional;  ///< with the functional-window fit
  std::vector<TrackErrorSummary> raw_physical;  ///< as flown, against the contact-point truth
  /// fitted and scored against the contact-point truth; empty without that calibration
  std::vector<TrackErrorSummary> calibrated_physical;
  const PaperSetRow* paper = nullptr;
  int slip_scored_runs = 0;           ///< scored runs with a slip_detection
  SlipDetectionScore slip_detection;  ///< their counts pooled (precision/recall of the pool)
};

struct Report {
  std::vector<double> segment_lengths_m;
  std::vector<ReportRun> runs;  ///< every run folder, for the per-run table (segments dropped)
  std::vector<GroupSummary> scenarios;  ///< in order of first appearance
  GroupSummary total;
  bool calibrated = false;
  CalibrationResult calibration;             ///< fitted on all segments
  CalibrationResult calibration_functional;  ///< fitted on the functional segments
  bool calibrated_physical = false;
  CalibrationResult calibration_physical;  ///< fitted against the contact-point truth
};

/// Groups `runs` by scenario name. The total row's paper values are the paper's total when the
/// batch holds all five paper sets. `calibration_functional` may be null when `calibration` is;
/// `calibration_physical` (the fit against the contact-point truth) is null for logs without
/// that truth or when the fit failed.
Report BuildReport(const std::vector<ReportRun>& runs, const std::vector<double>& lengths_m,
                   const CalibrationResult* calibration,
                   const CalibrationResult* calibration_functional = nullptr,
                   const CalibrationResult* calibration_physical = nullptr);

std::string ReportMarkdown(const Report& report);
/// Table II layout, one line per scenario and the total.
std::string ReportCsv(const Report& report);
/// Long format: scenario,variant,metric,length_m,n,p10,p25,p50,p75,p90,outliers; variants raw,
/// calibrated, raw_functional, calibrated_functional, raw_physical_truth and (when fitted)
/// calibrated_physical_truth.
std::string TrackErrorsCsv(const Report& report);
nlohmann::ordered_json ReportJson(const Report& report);

}  // namespace tacsim::metrics
