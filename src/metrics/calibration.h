#pragma once
// Calibration of the trackball scale k_scale and the EE-IMU heading offset phi_offset_deg, as the
// paper did (section VI-B): k minimises the |median| on-track error and phi_offset the |median|
// off-track error, pooled over all runs and segment lengths, by re-running the estimator on each
// run's log with candidate parameters.

#include <functional>
#include <string>
#include <vector>

#include "estimator/estimator_params.h"
#include "metrics/contact_phase.h"
#include "metrics/contact_truth.h"
#include "metrics/run_log.h"

namespace tacsim::metrics {

/// One run to calibrate on: its log, the estimator parameters it flew with (the starting point;
/// geometry, median window, ...), its contact transitions and scored phase.
struct CalibrationRun {
  std::string name;
  std::vector<LogRow> rows;
  estimator::EstimatorParams params;
  std::vector<ContactTransition> transitions;
  PhaseTimes phase;
  /// functional increments of the phase samples (FunctionalIncrements) when fitting on functional
  /// windows; Calibrate fills it from the run as flown when empty, so the mask is the flight's,
  /// not the candidate k's (a too-small k would otherwise rule windows out by itself)
  std::vector<bool> functional_increments;
};

struct CalibrationOptions {
  std::vector<double> segment_lengths_m{0.05, 0.1, 0.2, 0.25, 0.3, 0.5, 0.75, 1.0};
  int median_window = 0;  ///< 0 = each run's own; else the window used for the fit
  double k_scale_min = 0.5, k_scale_max = 2.0;
  double phi_offset_min_deg = -30.0, phi_offset_max_deg = 30.0;
  double k_scale_tolerance = 1e-7;  ///< relative
  double phi_offset_tolerance_deg = 1e-5;
  /// fit on the segments where the odometry was functional only (coverage windows)
  bool functional_only = false;
  /// what the segments are scored against: the motion-capture truth (the paper's) or, for
  /// simulated runs, the contact-point truth (no motion-capture noise in the true path)
  TruthSource truth = TruthSource::kMocap;
};

struct CalibrationResult {
  double k_scale = 1.0;         ///< absolute value for estimator.k_scale
  double phi_offset_deg = 0.0;  ///< absolute value for estimator.phi_offset_deg
  int median_window = 1;        ///< window of the fit (of the first run when runs differ)
  double on_track_median_before_pct = 0.0, on_track_median_after_pct = 0.0;
  double off_track_median_before_pct = 0.0, off_track_median_after_pct = 0.0;
  /// the fit sits at the end of its search range (no root inside): the data are far from
  /// calibrated operation (e.g. the odometry mostly lost contact), do not use it blindly
  bool k_scale_at_bound = false;
  bool phi_offset_at_bound = false;
  int segments = 0;     ///< pooled segments (all runs, all lengths)
  int evaluations = 0;  ///< estimator re-runs over all runs
};

/// Pooled medians of the on-track and off-track errors [% of segment length] of `runs`
/// re-estimated with k_scale, phi_offset_deg and the median window (0 = each run's own), over
/// all segments or the functional ones, scored against `truth`.
struct PooledMedians {
  double on_track_pct = 0.0;
  double off_track_pct = 0.0;
  int segments = 0;
};
PooledMedians EvaluateCalibration(const std::vector<CalibrationRun>& runs, double k_scale,
                                  double phi_offset_deg, int median_window,
                                  const std::vector<double>& segment_lengths_m,
                                  bool functional_only = false,
                                  TruthSource truth = TruthSource::kMocap);

/// Fits k_scale (root of the pooled median on-track error, which only depends on k and falls
/// with it) and then phi_offset_deg (root of the pooled median off-track error, which rises with
/// the offset), each by bracketing and bisection; falls back to a golden-section search for the
/// smallest |median| when the range holds no sign change.
/// @throws std::runtime_error when no run has a segment.
CalibrationResult Calibrate(const std::vector<CalibrationRun>& runs,
                            const CalibrationOptions& options = {});

/// Bracketing 1-D search: x in [lo, hi] where f changes sign (bisection to `tolerance`), else the
/// golden-section minimiser of |f| on [lo, hi]. `f` is evaluated at most ~100 times.
double FindZeroOrMinimum(const std::function<double(double)>& f, double lo, double hi,
                         double tolerance);

}  // namespace tacsim::metrics
