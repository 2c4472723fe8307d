#pragma once
// Analytic ground-truth sequences for the sensor unit tests, built independently of the models
// (Eigen's AngleAxis, not the models' rotation-vector helpers).

#include <Eigen/Core>
#include <Eigen/Geometry>
#include <cmath>
#include <vector>

#include "core/rotation.h"
#include "core/truth.h"

namespace tacsim::sensors::testing {

constexpr int64_t kPhysicsRateHz = 1000;
constexpr double kDt_s = 1e-3;

/// Orientation of a plate lying on a wall of yaw `wall_yaw_rad` (the wall frame S is
/// Rz(pi + yaw) in W: y out of the wall, z up, x left), rotated in the wall plane by
/// `roll_rad` about the wall normal.
inline Eigen::Matrix3d PlateOnWall(double wall_yaw_rad, double roll_rad) {
  return Rz(kPi + wall_yaw_rad) * Ry(roll_rad);
}

/// A ball of radius r at the back-to-wall side of a plate (wall at -y_P) rolling without slip.
/// The plate keeps the orientation R_WP and translates with v_W in the wall plane. No-slip at the
/// contact point c = center - r n (n = R_WP e_y, out of the wall) requires
///   v_W + w_W x (-r n) = 0  =>  w_W = (n x v_W) / r  (+ any spin about n, unobservable).
/// The ball's world orientation is integrated exactly per step (constant rate within the step) and
/// q_PBall = q_WP^-1 q_WBall is what the physics would report.
class RollingBall {
 public:
  RollingBall(const Eigen::Matrix3d& R_WP, double radius_m) : q_WP_(R_WP), radius_m_(radius_m) {}

  /// One physics step with plate velocity v_W [m/s] and extra spin about the normal [rad/s].
  void Step(const Eigen::Vector3d& v_W, double spin_radps = 0.0) {
    const Eigen::Vector3d n_W = q_WP_ * Eigen::Vector3d::UnitY();
    const Eigen::Vector3d w_W = n_W.cross(v_W) / radius_m_ + spin_radps * n_W;
    const double angle = w_W.norm() * kDt_s;
    if (angle > 0.0) {
      q_WBall_ = Eigen::Quaterniond(Eigen::AngleAxisd(angle, w_W.normalized())) * q_WBall_;
      q_WBall_.normalize();
    }
    travel_P_ += q_WP_.conjugate() * (v_W * kDt_s);
  }

  Eigen::Quaterniond q_PBall() const { return q_WP_.conjugate() * q_WBall_; }
  /// Integrated plate travel relative to the wall, in plate axes [m] (x left, z up).
  const Eigen::Vector3d& travel_P() const { return travel_P_; }
  /// World velocity of a plate-axes velocity (x_P, z_P components) [m/s].
  Eigen::Vector3d WorldVelocity(double vx_P, double vz_P) const {
    return q_WP_ * Eigen::Vector3d(vx_P, 0.0, vz_P);
  }

 private:
  Eigen::Quaterniond q_WP_;
  double radius_m_;
  Eigen::Quaterniond q_WBall_ = Eigen::Quaterniond::Identity();
  Eigen::Vector3d travel_P_ = Eigen::Vector3d::Zero();
};

/// A truth at rest with gravity on both IMUs for the sensor orientation R_WI (specific force
/// R_WI^T g e_z).
inline Truth RestingTruth(const Eigen::Matrix3d& R_WI = Eigen::Matrix3d::Identity()) {
  Truth truth;
  truth.q_W_ee_imu = Eigen::Quaterniond(R_WI);
  truth.ee_imu_accel_mps2 = R_WI.transpose() * Eigen::Vector3d(0, 0, kGravity_mps2);
  truth.body_imu_accel_mps2 = R_WI.transpose() * Eigen::Vector3d(0, 0, kGravity_mps2);
  return truth;
}

inline void SetTime(Tick tick, Truth* truth) {
  truth->tick = tick;
  truth->t_us = tick * 1000;
}

inline double Mean(const std::vector<double>& x) {
  double sum = 0.0;
  for (double v : x) sum += v;
  return sum / static_cast<double>(x.size());
}

inline double StdDev(const std::vector<double>& x) {
  const double mean = Mean(x);
  double sum = 0.0;
  for (double v : x) sum += (v - mean) * (v - mean);
  return std::sqrt(sum / static_cast<double>(x.size() - 1));
}

/// Root mean square (spread about zero, for zero-mean processes observed once per realization).
inline double Rms(const std::vector<double>& x) {
  double sum = 0.0;
  for (double v : x) sum += v * v;
  return std::sqrt(sum / static_cast<double>(x.size()));
}

}  // namespace tacsim::sensors::testing
