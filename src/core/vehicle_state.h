#pragma once
// The rigid-body state of the vehicle as the onboard software estimates it (world frame W, body
// frame B left-back-up): what the flight controller is fed, by the mocap state filter or the
// tactile-inertial filter.

#include <Eigen/Core>
#include <Eigen/Geometry>
#include <cstdint>

namespace tacsim {

struct VehicleState {
  int64_t t_us = 0;
  Eigen::Vector3d p_WB = Eigen::Vector3d::Zero();
  Eigen::Vector3d v_WB_W = Eigen::Vector3d::Zero();
  Eigen::Quaterniond q_WB = Eigen::Quaterniond::Identity();
  Eigen::Vector3d w_WB_B = Eigen::Vector3d::Zero();  ///< body gyro [rad/s]
  bool valid = false;
};

}  // namespace tacsim
