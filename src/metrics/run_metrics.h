#pragma once
// Per-run scores on a run log (paper section VI): path lengths, on-track
// and off-track errors per segment length, yaw error, coverage (and its sensitivity), final TCP
// error and body error in the wall frame.

#include <string>
#include <vector>

#include "core/kinematics.h"
#include "metrics/contact_phase.h"
#include "metrics/coverage.h"
#include "metrics/feedback_score.h"
#include "metrics/phase_samples.h"
#include "metrics/run_log.h"
#include "metrics/slip_scoring.h"
#include "metrics/statistics.h"
#include "metrics/track_errors.h"

namespace tacsim::metrics {

/// The metric choices a reader needs to compare runs; metrics.json writes them out.
struct MetricsConfig {
  /// segment lengths l of the on/off-track errors [m]
  std::vector<double> segment_lengths_m{0.05, 0.1, 0.2, 0.25, 0.3, 0.5, 0.75, 1.0};
  CoverageParams coverage;
  /// coverage is also reported with min_ratio replaced by each of these
  std::vector<double> coverage_sensitivity_ratios{0.25, 0.75};
  TruthSource truth = TruthSource::kMocap;  ///< what the errors are scored against
};

/// On/off-track statistics of the segments of one length.
struct TrackErrorSummary {
  double length_m = 0.0;
  int segments = 0;        ///< segments cut at this length
  BoxStats on_track_pct;   ///< over all segments
  BoxStats off_track_pct;  ///< over the segments whose angle is defined (both chords non-empty)
};

/// Coverage with another "functional" ratio.
struct CoverageSensitivity {
  double min_ratio = 0.0;
  double coverage_pct = 0.0;
};

struct RunMetrics {
  double t_contact_s = -1.0;
  double t_aligned_s = -1.0;
  double path_length_true_m = 0.0;  ///< wall-plane true TCP path of the contact phase
  double path_length_odom_m = 0.0;  ///< wall-plane odometry path over the same samples
  double coverage_pct = 0.0;
  CoverageParams coverage_params;
  std::vector<CoverageSensitivity> coverage_sensitivity;
  Stats yaw_error_deg;  ///< gamma_SB,est - gamma_SB,true over the in-contact rows of the phase
  double tcp_error_final_m = 0.0;  ///< wall-plane TCP error at the last in-contact row
  double body_error_x_mean_m = 0.0, body_error_y_mean_m = 0.0, body_error_z_mean_m = 0.0;
  double body_error_rms_m = 0.0;
  int contact_rows = 0;
  std::vector<TrackErrorSummary> track_errors;  ///< one per configured segment length
  std::vector<SegmentError> segments;           ///< every segment of every length
  /// dual-ball slip flag against the truth; only scored (and in metrics.json) when the estimator
  /// ran with fusion = dual_ball, so the paper runs' metrics.json keep their keys
  bool has_slip_detection = false;
  SlipDetectionScore slip_detection;
  FeedbackScore feedback;  ///< path tracking and the fed position's error
};

/// The segments of every length, in the order of `lengths_m`, each marked functional when all
/// its increments lie in covered windows of `coverage`.
std::vector<SegmentError> AllSegmentErrors(const PhaseSamples& samples,
                                           const std::vector<double>& lengths_m,
                                           const CoverageParams& coverage = {});

/// Marks each segment functional when all its increments begin+1..end are.
void MarkFunctional(const std::vector<bool>& functional_increments,
                    std::vector<SegmentError>* segments);

/// The segments marked functional.
std::vector<SegmentError> FunctionalOnly(const std::vector<SegmentError>& segments);

/// Per-length statistics of `segments` (which may pool several runs).
std::vector<TrackErrorSummary> SummarizeTrackErrors(const std::vector<SegmentError>& segments,
                                                    const std::vector<double>& lengths_m);

/// Coverage samples of the phase.
std::vector<CoverageSample> CoverageSamples(const PhaseSamples& samples);

/// Scores the contact phase [phase.t_contact_us, phase.t_end_us) of `rows`, i.e. from first
/// stable contact until the end of the path.
RunMetrics ComputeRunMetrics(const std::vector<LogRow>& rows, const PhaseTimes& phase,
                             const EeGeometry& geometry, const MetricsConfig& config = {});

}  // namespace tacsim::metrics
