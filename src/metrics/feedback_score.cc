#include "metrics/feedback_score.h"

#include <algorithm>
#include <cmath>

namespace tacsim::metrics {

FeedbackScore ScoreFeedback(const PhaseSamples& samples) {
  FeedbackScore score;
  double squares = 0.0;
  size_t last_path_row = samples.size();
  for (size_t i = 0; i < samples.size(); ++i) {
    const LogRow& row = samples.rows[i];
    score.tactile = score.tactile || row.feedback_tactile;
    if (!row.trajectory_active) continue;
    const Eigen::Vector3d& p_SO_true = samples.truth[i].p_SO;
    const double error_m =
        Eigen::Vector2d(p_SO_true.x() - row.p_SO_des.x(), p_SO_true.z() - row.p_SO_des.z()).norm();
    squares += error_m * error_m;
    score.tcp_tracking_max_m = std::max(score.tcp_tracking_max_m, error_m);
    ++score.tracking_rows;
    last_path_row = i;
  }
  if (score.tracking_rows == 0) return score;
  score.tcp_tracking_rms_m = std::sqrt(squares / score.tracking_rows);
  const LogRow& last = samples.rows[last_path_row];
  const Eigen::Vector3d& p_SB_true = samples.truth[last_path_row].p_SB;
  score.body_error_final_m = (last.p_SB_feedback - p_SB_true).norm();
  score.odometry_body_error_final_m = (last.p_SB_est - p_SB_true).norm();
  return score;
}

}  // namespace tacsim::metrics
