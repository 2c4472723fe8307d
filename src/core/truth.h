#pragma once
// Ground truth extracted from the physics each tick (src/sim fills it). Plain Eigen, so the sensor
// models and the metrics never see MuJoCo.

#include <Eigen/Core>
#include <Eigen/Geometry>
#include <cstdint>

namespace tacsim {

/// One trackball's truth. P is the EE plate frame (= E after the revolute joint).
struct BallTruth {
  Eigen::Quaterniond q_PBall = Eigen::Quaterniond::Identity();  ///< ball orientation in the plate
  Eigen::Vector3d w_PBall_P =
      Eigen::Vector3d::Zero();                         ///< ball angular velocity rel. plate [rad/s]
  Eigen::Vector3d p_WC = Eigen::Vector3d::Zero();      ///< contact point (valid when in contact)
  Eigen::Vector3d v_slip_W = Eigen::Vector3d::Zero();  ///< ball material at contact rel. wall [m/s]
  double normal_force_n = 0.0;
  double friction_force_n = 0.0;  ///< tangential contact force magnitude
  bool in_contact = false;
};

struct Truth {
  int64_t tick = 0;
  int64_t t_us = 0;
  // body B
  Eigen::Vector3d p_WB = Eigen::Vector3d::Zero();
  Eigen::Quaterniond q_WB = Eigen::Quaterniond::Identity();
  Eigen::Vector3d v_WB_W = Eigen::Vector3d::Zero();
  Eigen::Vector3d w_WB_B = Eigen::Vector3d::Zero();
  // end-effector joints (paper convention)
  double d_m = 0.0;
  double d_vel_mps = 0.0;
  double theta_rad = 0.0;
  double theta_vel_radps = 0.0;
  // pivot E, plate P (= E rotated by theta), TCP O (nominal tip of the sensing ball)
  Eigen::Vector3d p_WE = Eigen::Vector3d::Zero();
  Eigen::Quaterniond q_WP = Eigen::Quaterniond::Identity();
  Eigen::Vector3d p_WO = Eigen::Vector3d::Zero();
  Eigen::Vector3d v_WO_W = Eigen::Vector3d::Zero();
  // inertial sensor sites: angular rate and specific force in the site frame; in a Simulation
  // fresh only at the ticks an IMU samples (VehiclePlant::SetSensorReads), else the last values
  Eigen::Vector3d ee_imu_gyro_radps = Eigen::Vector3d::Zero();
  Eigen::Vector3d ee_imu_accel_mps2 = Eigen::Vector3d::Zero();
  Eigen::Quaterniond q_W_ee_imu = Eigen::Quaterniond::Identity();
  Eigen::Vector3d body_imu_gyro_radps = Eigen::Vector3d::Zero();
  Eigen::Vector3d body_imu_accel_mps2 = Eigen::Vector3d::Zero();
  // trackballs: [0] the 19 mm sensing ball, [1] the 13 mm second ball
  BallTruth ball[2];
  Eigen::Vector3d f_contact_W = Eigen::Vector3d::Zero();  ///< total ball-wall force on the EE
  // wall: surface frame with the S orientation (y = outward normal, z up) at the nominal point
  Eigen::Vector3d p_W_wall = Eigen::Vector3d::Zero();
  Eigen::Quaterniond q_W_wall = Eigen::Quaterniond::Identity();
  // actuators
  double rotor_thrust_n[4] = {0, 0, 0, 0};
  /// A rotor disk, the frame or a leg (the vehicle body's collision geoms) touches the wall: a
  /// real vehicle would have broken a propeller, so the run fails as a crash.
  bool vehicle_touches_wall = false;
};

}  // namespace tacsim
