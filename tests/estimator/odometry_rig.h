#pragma once
// Test helpers: feed hand-made samples to a TactileOdometry and generate the cumulative trackball
// counts of a known TCP path drawn in the wall frame S.

#include <Eigen/Core>
#include <cmath>
#include <cstdint>
#include <functional>
#include <vector>

#include "estimator/tactile_odometry.h"

namespace tacsim::estimator::odometry_test {

/// Nominal trackball constant pi * 0.019 / 425 [m/count], computed by hand.
constexpr double kK0 = 1.4044767157224959e-4;
constexpr double kDeg = 3.14159265358979323846 / 180.0;

/// One estimator plus its last output; every feed call stamps a sample at t_us.
struct OdometryRig {
  explicit OdometryRig(const EstimatorParams& params = EstimatorParams{}) : odometry(params) {}

  void Attitude(int64_t t_us, double phi_rad, double theta_rad = 0.0) {
    AttitudeSample s;
    s.t_us = t_us;
    s.phi_rad = phi_rad;
    s.theta_rad = theta_rad;
    odometry.OnEeAttitude(s);
  }
  void BodyAttitude(int64_t t_us, double phi_rad, double theta_rad) {
    AttitudeSample s;
    s.t_us = t_us;
    s.phi_rad = phi_rad;
    s.theta_rad = theta_rad;
    odometry.OnBodyAttitude(s);
  }
  void Joints(int64_t t_us, double d_m, double theta_rad) {
    JointSample s;
    s.t_us = t_us;
    s.d_m = d_m;
    s.theta_rad = theta_rad;
    odometry.OnJoints(s);
  }
  bool Ball(int64_t t_us, int64_t counts_x, int64_t counts_z) {
    TrackballSample s;
    s.t_us = t_us;
    s.counts_x = counts_x;
    s.counts_z = counts_z;
    return odometry.OnTrackball(s, &out);
  }
  /// Neutral inputs, the baseline sample at t = 0 and contact latched at t = 0.
  void StartAtOrigin(double phi_rad = 0.0) {
    Attitude(0, phi_rad);
    Joints(0, 0.0, 0.0);
    Ball(0, 0, 0);
    odometry.StartContact(0);
  }

  TactileOdometry odometry;
  EstimatorOutput out;
};

/// One 20 Hz sample of a generated trace.
struct TraceSample {
  int64_t t_us = 0;
  int64_t counts_x = 0;  ///< cumulative along x_O
  int64_t counts_z = 0;  ///< cumulative along z_O
  double phi_rad = 0.0;  ///< plate heading reported at t_us
  Eigen::Vector3d p_SO_true = Eigen::Vector3d::Zero();
  double path_length_m = 0.0;  ///< true distance travelled since t = 0
};

/// Counts of a TCP path p_S(t) (p_S(0) = 0, y = 0) rolled by a ball whose plate heading is
/// phi(t), read every 50 ms. The O-frame displacement is dp_O = Ry(-phi) dp_S, written out by hand:
/// dO_x = cos(phi) dx - sin(phi) dz, dO_z = sin(phi) dx + cos(phi) dz. With `held_phi` the heading
/// over each 50 ms interval is the one reported at its end (the estimator's model, so only the
/// quantisation remains); otherwise phi varies continuously and is integrated at 1 kHz.
/// `k_true` is the metres per count of the physical ball (k0 unless slip is modelled).
inline std::vector<TraceSample> MakeTrace(const std::function<Eigen::Vector3d(double)>& p_S,
                                          const std::function<double(double)>& phi,
                                          double duration_s, bool held_phi, double k_true = kK0) {
  constexpr int kSubsteps = 50;  // 1 kHz inside a 20 Hz sample
  std::vector<TraceSample> trace;
  double o_x = 0.0, o_z = 0.0, length = 0.0;
  const int n = static_cast<int>(std::lround(duration_s * 20.0));
  for (int i = 0; i <= n; ++i) {
    const double t = 0.05 * i;
    if (i > 0) {
      for (int j = 1; j <= kSubsteps; ++j) {
        const double t0 = t - 0.05 + 0.001 * (j - 1), t1 = t - 0.05 + 0.001 * j;
        const Eigen::Vector3d dp = p_S(t1) - p_S(t0);
        const double a = held_phi ? phi(t) : phi(0.5 * (t0 + t1));
        o_x += std::cos(a) * dp.x() - std::sin(a) * dp.z();
        o_z += std::sin(a) * dp.x() + std::cos(a) * dp.z();
        length += dp.norm();
      }
    }
    TraceSample s;
    s.t_us = static_cast<int64_t>(std::llround(t * 1e6));
    s.counts_x = std::llround(o_x / k_true);
    s.counts_z = std::llround(o_z / k_true);
    s.phi_rad = phi(t);
    s.p_SO_true = p_S(t);
    s.path_length_m = length;
    trace.push_back(s);
  }
  return trace;
}

/// Feeds a trace (attitude then trackball at each sample time; contact at t = 0) and calls
/// `check(sample, output)` after each trackball sample after the first.
inline void RunTrace(OdometryRig* rig, const std::vector<TraceSample>& trace,
                     const std::function<void(const TraceSample&, const EstimatorOutput&)>& check) {
  rig->Joints(0, 0.0, 0.0);
  for (size_t i = 0; i < trace.size(); ++i) {
    const TraceSample& s = trace[i];
    rig->Attitude(s.t_us, s.phi_rad);
    rig->Ball(s.t_us, s.counts_x, s.counts_z);
    if (i == 0) rig->odometry.StartContact(s.t_us);
    if (check && i > 0) check(s, rig->out);
  }
}

}  // namespace tacsim::estimator::odometry_test
