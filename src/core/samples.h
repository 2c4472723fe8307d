#pragma once
// Plain timestamped samples: exactly what the onboard software receives. The sensor models in
// src/sensors produce them from ground truth; the estimator and the controller consume them; a
// replayed real-flight log produces them too.

#include <Eigen/Core>
#include <Eigen/Geometry>
#include <cstdint>

namespace tacsim {

/// Trackball driver output (paper's /trackballX19/position): cumulative counts since the last
/// reset, in the odometry frame O: x along the plate's horizontal axis (left), z along its
/// vertical axis (up).
struct TrackballSample {
  int64_t t_us = 0;
  int64_t counts_x = 0;  ///< cumulative counts along x_O
  int64_t counts_z = 0;  ///< cumulative counts along z_O
};

/// Teensy joint-state message: linear compliance d and revolute angle theta (paper convention,
/// R_BE = Rz(theta), d <= 0 in compression), with finite-difference velocities.
struct JointSample {
  int64_t t_us = 0;
  double d_m = 0.0;
  double d_vel_mps = 0.0;
  double theta_rad = 0.0;
  double theta_vel_radps = 0.0;
};

/// Raw inertial sample in the IMU's sensor frame.
struct ImuSample {
  int64_t t_us = 0;
  Eigen::Vector3d gyro_radps = Eigen::Vector3d::Zero();  ///< angular rate, sensor frame
  Eigen::Vector3d accel_mps2 = Eigen::Vector3d::Zero();  ///< specific force, sensor frame
};

/// Attitude-filter output of an IMU: orientation of the sensor frame in the world (gravity-aligned,
/// heading arbitrary) and the two gravity-referenced angles the estimator uses.
struct AttitudeSample {
  int64_t t_us = 0;
  Eigen::Quaterniond q_WI = Eigen::Quaterniond::Identity();
  /// rotation about the sensor's y axis (the wall normal on the EE plate): the paper's phi_IMU
  double phi_rad = 0.0;
  /// rotation about the sensor's x axis: the paper's theta_IMU
  double theta_rad = 0.0;
};

/// Motion-capture pose of a rigid body in the world frame W.
struct MocapSample {
  int64_t t_us = 0;
  Eigen::Vector3d p_W = Eigen::Vector3d::Zero();
  Eigen::Quaterniond q_W = Eigen::Quaterniond::Identity();
};

/// The newest sample of every stream (default-constructed until the first one arrives): what the
/// sensor models hand the onboard stack each tick.
struct SensorReadings {
  TrackballSample trackball[2];  ///< [0] X19 sensing ball, [1] X13 second ball
  JointSample joints;
  ImuSample ee_imu;
  AttitudeSample ee_attitude;  ///< attitude filter on the EE IMU (phi_IMU, theta_IMU)
  ImuSample body_imu;
  AttitudeSample body_attitude;  ///< attitude filter on the body IMU
  MocapSample mocap_body;
  MocapSample mocap_wall;
};

/// One flag per stream of SensorReadings.
struct SensorFlags {
  bool trackball[2] = {false, false};
  bool joints = false;
  bool ee_imu = false;
  bool ee_attitude = false;
  bool body_imu = false;
  bool body_attitude = false;
  bool mocap_body = false;
  bool mocap_wall = false;
};

}  // namespace tacsim
