#include "sensors/attitude_filter.h"

#include <cmath>
#include <stdexcept>

#include "core/rotation.h"
#include "sensors/so3.h"

namespace tacsim::sensors {

GravityAngles GravityAnglesFromUp(const Eigen::Vector3d& up_I) {
  GravityAngles angles;
  angles.phi_rad = std::atan2(-up_I.x(), up_I.z());
  angles.theta_rad = std::atan2(up_I.y(), std::hypot(up_I.x(), up_I.z()));
  return angles;
}

GravityAngles GravityAnglesOf(const Eigen::Quaterniond& q_WI) {
  return GravityAnglesFromUp(q_WI.conjugate() * Eigen::Vector3d::UnitZ());
}

void ApplyPhiBias(double phi_bias_rad, AttitudeSample* sample) {
  if (phi_bias_rad == 0.0) return;
  sample->q_WI =
      (sample->q_WI * Eigen::Quaterniond(Eigen::AngleAxisd(phi_bias_rad, Eigen::Vector3d::UnitY())))
          .normalized();
  const GravityAngles angles = GravityAnglesOf(sample->q_WI);
  sample->phi_rad = angles.phi_rad;
  sample->theta_rad = angles.theta_rad;
}

AttitudeFilter::AttitudeFilter(double gain_p_per_s, double gain_i_per_s2)
    : kp_(gain_p_per_s), ki_(gain_i_per_s2) {
  if (!(kp_ >= 0.0) || !(ki_ >= 0.0)) {
    throw std::invalid_argument("attitude filter gains must be >= 0");
  }
}

void AttitudeFilter::Reset() {
  initialized_ = false;
  last_t_us_ = 0;
  q_WI_.setIdentity();
  gyro_bias_.setZero();
}

bool AttitudeFilter::Update(const ImuSample& imu, AttitudeSample* attitude) {
  const double accel_norm = imu.accel_mps2.norm();
  if (!initialized_) {
    // start only from a near-static sample: one taken in free fall (the vehicle settling onto its
    // feet at t = 0) is pure noise and would start the filter tens of degrees off
    if (!(accel_norm > 0.5 * kGravity_mps2 && accel_norm < 1.5 * kGravity_mps2)) return false;
    // smallest rotation taking the measured up direction onto the world's e_z
    q_WI_ =
        Eigen::Quaterniond::FromTwoVectors(imu.accel_mps2 / accel_norm, Eigen::Vector3d::UnitZ());
    initialized_ = true;
  } else {
    const double dt_s = 1e-6 * static_cast<double>(imu.t_us - last_t_us_);
    Eigen::Vector3d error = Eigen::Vector3d::Zero();
    if (accel_norm > 0.0) {
      const Eigen::Vector3d up_meas_I = imu.accel_mps2 / accel_norm;
      const Eigen::Vector3d up_est_I = q_WI_.conjugate() * Eigen::Vector3d::UnitZ();
      error = up_meas_I.cross(up_est_I);
    }
    if (dt_s > 0.0) {
      if (ki_ > 0.0) gyro_bias_ -= ki_ * dt_s * error;
      const Eigen::Vector3d w_WI_I = imu.gyro_radps - gyro_bias_ + kp_ * error;
      q_WI_ = (q_WI_ * QuaternionFromRotationVector(dt_s * w_WI_I)).normalized();
    }
  }
  last_t_us_ = imu.t_us;
  attitude->t_us = imu.t_us;
  attitude->q_WI = q_WI_;
  const GravityAngles angles = GravityAnglesOf(q_WI_);
  attitude->phi_rad = angles.phi_rad;
  attitude->theta_rad = angles.theta_rad;
  return true;
}

}  // namespace tacsim::sensors
