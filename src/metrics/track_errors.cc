#include "metrics/track_errors.h"

#include <cmath>

namespace tacsim::metrics {

double SignedAngleAboutWallNormal(const Eigen::Vector2d& a, const Eigen::Vector2d& b) {
  // (a x b) . y for a = (a_x, 0, a_z), b = (b_x, 0, b_z) is a_z b_x - a_x b_z
  return std::atan2(a.y() * b.x() - a.x() * b.y(), a.dot(b));
}

std::vector<SegmentError> SegmentErrors(const std::vector<Eigen::Vector2d>& p_true,
                                        const std::vector<Eigen::Vector2d>& p_est,
                                        double length_m) {
  std::vector<SegmentError> segments;
  const size_t n = std::min(p_true.size(), p_est.size());
  if (n < 2 || !(length_m > 0.0)) return segments;
  size_t begin = 0;
  double length_true = 0.0, length_odom = 0.0;
  for (size_t i = 1; i < n; ++i) {
    length_true += (p_true[i] - p_true[i - 1]).norm();
    length_odom += (p_est[i] - p_est[i - 1]).norm();
    if (length_true < length_m) continue;
    SegmentError e;
    e.nominal_length_m = length_m;
    e.begin = begin;
    e.end = i;
    e.length_true_m = length_true;
    e.length_odom_m = length_odom;
    const Eigen::Vector2d chord_true = p_true[i] - p_true[begin];
    const Eigen::Vector2d chord_odom = p_est[i] - p_est[begin];
    e.chord_true_m = chord_true.norm();
    e.chord_odom_m = chord_odom.norm();
    e.angle_defined = e.chord_true_m > 0.0 && e.chord_odom_m > 0.0;
    e.angle_rad = e.angle_defined ? SignedAngleAboutWallNormal(chord_true, chord_odom) : 0.0;
    e.on_track_m = length_true - length_odom;
    e.off_track_m = std::tan(e.angle_rad) * e.chord_true_m;
    segments.push_back(e);
    begin = i;
    length_true = length_odom = 0.0;
  }
  return segments;
}

}  // namespace tacsim::metrics
