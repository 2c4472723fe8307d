#pragma once
// PX4-like cascaded multicopter controller: position (P) -> velocity (PID, anti-windup) ->
// acceleration and thrust vector -> attitude (quaternion P) -> body rates (PID) -> torques ->
// mixer. Position runs at position_rate_hz, attitude and rates at attitude_rate_hz.

#include <Eigen/Core>
#include <array>

#include "control/flight_control_params.h"
#include "control/mixer.h"
#include "control/vehicle_state.h"
#include "core/airframe.h"

namespace tacsim::control {

/// What the controller knows of its airframe (its configuration, not the simulator's truth).
struct AirframeModel {
  double mass_kg = 2.2;
  Eigen::Matrix3d inertia_B_kgm2 = Eigen::Vector3d(0.03, 0.05, 0.07).asDiagonal();
  std::array<Rotor, 4> rotors = XRotorLayout(0.174);
  double torque_coeff_m = 0.016;
  double max_thrust_n = 8.5;
};

class FlightController {
 public:
  FlightController(const FlightControlParams& params, const AirframeModel& airframe);

  void Reset();
  /// Position loop; call at position_rate_hz with the loop period.
  void UpdatePosition(const VehicleState& state, const PositionSetpoint& setpoint, double dt_s);
  /// Attitude and rate loops; call at attitude_rate_hz. Returns rotor thrusts.
  RotorCommand UpdateAttitude(const VehicleState& state, double dt_s);
  /// Motors off (on the ground after landing): integrators reset.
  RotorCommand Idle();

  const AttitudeSetpoint& attitude_setpoint() const { return s_.attitude_setpoint; }
  const Eigen::Vector3d& rate_setpoint_B() const { return s_.rate_setpoint_B; }
  const Eigen::Vector3d& torque_B() const { return s_.torque_B; }
  const Eigen::Vector3d& velocity_integral() const { return s_.velocity_integral; }

 private:
  FlightControlParams params_;
  AirframeModel airframe_;
  Mixer mixer_;
  /// Everything Reset clears; Reset assigns State{}.
  struct State {
    AttitudeSetpoint attitude_setpoint;
    Eigen::Vector3d velocity_integral = Eigen::Vector3d::Zero();
    Eigen::Vector3d rate_integral = Eigen::Vector3d::Zero();
    Eigen::Vector3d previous_rate_error = Eigen::Vector3d::Zero();
    Eigen::Vector3d rate_setpoint_B = Eigen::Vector3d::Zero();
    Eigen::Vector3d torque_B = Eigen::Vector3d::Zero();
    bool has_attitude_setpoint = false;
  };
  State s_;
};

/// Attitude whose z axis is `z_W` and whose x axis heads `yaw_rad` (projected).
Eigen::Quaterniond AttitudeFromThrustAndYaw(const Eigen::Vector3d& z_W, double yaw_rad);

}  // namespace tacsim::control
