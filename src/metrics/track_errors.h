#pragma once
// On-track and off-track errors (paper eqs 18-20) over consecutive segments
// of constant ground-truth path length in the wall plane.

#include <Eigen/Core>
#include <vector>

namespace tacsim::metrics {

/// The wall-plane (x, z) components of a position in S: the metrics ignore the wall normal y.
inline Eigen::Vector2d WallPlane(const Eigen::Vector3d& p_S) { return {p_S.x(), p_S.z()}; }

/// Errors of one segment [begin, end] (sample indices; increments begin+1 .. end).
struct SegmentError {
  double nominal_length_m = 0.0;  ///< the segment length l the segment was cut for
  size_t begin = 0, end = 0;
  double length_true_m = 0.0;  ///< L_true: sum of |dp_true| over the segment's increments (eq 18)
  double length_odom_m = 0.0;  ///< L_odom: the same increments of the estimate (eq 18)
  double chord_true_m = 0.0;   ///< |p_true(end) - p_true(begin)|
  double chord_odom_m = 0.0;   ///< |p_est(end) - p_est(begin)|
  /// Signed angle from the true chord to the estimated chord about +y_S (the wall normal,
  /// pointing toward the UAV): positive = the estimate is turned counter-clockwise as seen from
  /// the UAV. atan2(cross, dot) with cross = (c_true x c_est) . y_S. 0 when a chord is empty.
  double angle_rad = 0.0;
  bool angle_defined = false;  ///< both chords non-empty
  double on_track_m = 0.0;     ///< eq 19: L_true - L_odom (> 0: odometry too short, e.g. slip)
  double off_track_m = 0.0;    ///< eq 20: tan(angle) * |chord_true|
  /// every increment lies in a covered coverage window (the odometry was functional throughout;
  /// metrics/coverage.h): the functional-window variant of the scores pools only these
  bool functional = true;

  /// Errors in percent of the segment's ground-truth length L_true (which is l up to the
  /// overshoot of its last sample).
  double on_track_pct() const { return 100.0 * on_track_m / length_true_m; }
  double off_track_pct() const { return 100.0 * off_track_m / length_true_m; }
};

/// Cuts the samples into consecutive segments of true path length `length_m`: a segment starts
/// at sample a, ends at the first sample b with s(b) - s(a) >= length_m (s = cumulative true path
/// length in the wall plane), and the next one starts at b; the trailing partial segment is
/// dropped. `p_true` and `p_est` are matched samples (same index = same time) in the wall plane.
std::vector<SegmentError> SegmentErrors(const std::vector<Eigen::Vector2d>& p_true,
                                        const std::vector<Eigen::Vector2d>& p_est, double length_m);

/// Signed angle from a to b about +y_S for wall-plane vectors (x, z): atan2(a_z b_x - a_x b_z,
/// a . b).
double SignedAngleAboutWallNormal(const Eigen::Vector2d& a, const Eigen::Vector2d& b);

}  // namespace tacsim::metrics
