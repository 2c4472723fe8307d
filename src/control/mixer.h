#pragma once
// Quadrotor mixer: collective thrust and body torques -> four rotor thrusts, with saturation
// handling that keeps roll and pitch first and gives yaw only the remaining headroom (PX4-like).

#include <Eigen/Core>
#include <array>

#include "control/vehicle_state.h"
#include "core/airframe.h"

namespace tacsim::control {

class Mixer {
 public:
  Mixer(const std::array<Rotor, 4>& rotors, double torque_coeff_m, double max_thrust_n);

  /// torque_B about x_B, y_B, z_B [N m]. Returns rotor thrusts within [0, max_thrust_n].
  RotorCommand Mix(double thrust_n, const Eigen::Vector3d& torque_B) const;

  /// Wrench (thrust, torque_B) produced by the given rotor thrusts.
  Eigen::Vector4d Wrench(const RotorCommand& command) const;

 private:
  Eigen::Matrix4d allocation_;  // rotor thrusts -> (T, tau_x, tau_y, tau_z)
  Eigen::Matrix4d allocation_inverse_;
  double max_thrust_n_;
};

}  // namespace tacsim::control
