#pragma once
// Setpoint and state types of the flight controller (world frame W, body frame B left-back-up).

#include <Eigen/Core>
#include <Eigen/Geometry>

#include "core/vehicle_state.h"

namespace tacsim::control {

/// The flight controller's estimate of the vehicle state.
using tacsim::VehicleState;

/// Position and yaw setpoint (the planner's 20 Hz output), PX4 TrajectorySetpoint-like.
struct PositionSetpoint {
  Eigen::Vector3d p_WB = Eigen::Vector3d::Zero();
  Eigen::Vector3d v_WB_W_ff = Eigen::Vector3d::Zero();  ///< velocity feed-forward
  double yaw_rad = 0.0;                                 ///< heading of x_B
};

/// Output of the position loop, input of the attitude loop.
struct AttitudeSetpoint {
  Eigen::Quaterniond q_WB = Eigen::Quaterniond::Identity();
  double thrust_n = 0.0;  ///< collective thrust along z_B
};

/// Four rotor thrust commands [N].
struct RotorCommand {
  double thrust_n[4] = {0, 0, 0, 0};
};

}  // namespace tacsim::control
