#pragma once
// Coverage: the share of the true TCP path of the contact phase travelled with functional
// odometry (paper Table II "percentage of traveled distance with functional odometry"; the paper
// does not define "functional").

#include <Eigen/Core>
#include <vector>

namespace tacsim::metrics {

/// When odometry counts as functional. The true wall-plane path of the contact phase is cut into
/// consecutive windows: a window starts at sample a and ends at the first sample b with
/// s(b) - s(a) >= window_m (s = cumulative true path length); the next window starts at b; the
/// trailing partial window is kept. A window is covered when, for every sample a+1..b, the
/// spring is compressed by more than min_compression_m (measured joint: d < -min_compression_m)
/// and the estimate is valid, and L_odom >= min_ratio * L_true over the window.
struct CoverageParams {
  double window_m = 0.02;
  double min_compression_m = 0.001;
  double min_ratio = 0.5;
};

/// Matched samples of the contact phase.
struct CoverageSample {
  Eigen::Vector2d p_true = Eigen::Vector2d::Zero();  ///< true TCP in the wall plane (x, z) [m]
  Eigen::Vector2d p_est = Eigen::Vector2d::Zero();   ///< estimated TCP in the wall plane [m]
  double d_m = 0.0;                                  ///< measured linear joint (<= 0 compressed)
  bool est_valid = false;
};

/// 100 * (true length of the covered windows) / (true length of all windows); 0 when the true
/// path is empty.
double CoveragePct(const std::vector<CoverageSample>& samples, const CoverageParams& params);

/// Per sample i: the increment (i-1 -> i) lies in a covered window (the windows of
/// CoveragePct); [0] is false. The functional-window scoring pools only segments inside these.
std::vector<bool> FunctionalIncrements(const std::vector<CoverageSample>& samples,
                                       const CoverageParams& params);

}  // namespace tacsim::metrics
