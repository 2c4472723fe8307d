#pragma once
// How well the vehicle flew the commanded wall path, and how good the position it was fed was
// (the same scores for mission.feedback mocap and tactile, side by side).

#include "metrics/phase_samples.h"

namespace tacsim::metrics {

struct FeedbackScore {
  bool tactile = false;  ///< the controller was fed the tactile-inertial estimate after t_c
  /// true TCP (in the true S) against the commanded path point p_SO_des in the wall plane (x, z),
  /// over the rows that fly the path (FOLLOW)
  double tcp_tracking_rms_m = 0.0;
  double tcp_tracking_max_m = 0.0;
  int tracking_rows = 0;
  /// at the last row of the path: |p_SB,feedback - p_SB,true| (the position the controller was
  /// fed, in the latched S, against the truth in the true S, as e_B of Fig. 8) [m]
  double body_error_final_m = 0.0;
  /// the tactile odometry's own |p_SB,est - p_SB,true| at the same row [m]
  double odometry_body_error_final_m = 0.0;
};

/// Scores the contact phase; zeros (tracking_rows = 0) when the path was never flown.
FeedbackScore ScoreFeedback(const PhaseSamples& samples);

}  // namespace tacsim::metrics
