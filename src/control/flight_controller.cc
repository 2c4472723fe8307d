#include "control/flight_controller.h"

#include <algorithm>
#include <cmath>

#include "control/flight_control_rules.h"
#include "core/rotation.h"

namespace tacsim::control {
namespace {

Eigen::Vector3d ToVector(const std::array<double, 3>& a) { return {a[0], a[1], a[2]}; }

Eigen::Vector3d Clamp(const Eigen::Vector3d& v, double limit) {
  return v.cwiseMax(-limit).cwiseMin(limit);
}

}  // namespace

Eigen::Quaterniond AttitudeFromThrustAndYaw(const Eigen::Vector3d& z_W, double yaw_rad) {
  const Eigen::Vector3d z = z_W.normalized();
  const Eigen::Vector3d x_heading(std::cos(yaw_rad), std::sin(yaw_rad), 0.0);
  Eigen::Vector3d y = z.cross(x_heading);
  if (y.norm() < 1e-6) y = Eigen::Vector3d::UnitY();
  y.normalize();
  const Eigen::Vector3d x = y.cross(z);
  Eigen::Matrix3d R;
  R.col(0) = x;
  R.col(1) = y;
  R.col(2) = z;
  return Eigen::Quaterniond(R);
}

FlightController::FlightController(const FlightControlParams& params, const AirframeModel& airframe)
    : params_(params),
      airframe_(airframe),
      mixer_(airframe.rotors, airframe.torque_coeff_m, airframe.max_thrust_n) {
  RuleCheck rules("flight_control.");
  CheckRules(params, &rules);
  rules.ThrowIfBroken();
}

void FlightController::Reset() { s_ = State{}; }

void FlightController::UpdatePosition(const VehicleState& state, const PositionSetpoint& setpoint,
                                      double dt_s) {
  const Eigen::Vector3d pos_p = ToVector(params_.pos_p);
  const Eigen::Vector3d vel_p = ToVector(params_.vel_p);
  const Eigen::Vector3d vel_i = ToVector(params_.vel_i);

  Eigen::Vector3d v_sp_W = pos_p.cwiseProduct(setpoint.p_WB - state.p_WB) + setpoint.v_WB_W_ff;
  const double v_xy = v_sp_W.head<2>().norm();
  if (v_xy > params_.max_speed_xy_mps) v_sp_W.head<2>() *= params_.max_speed_xy_mps / v_xy;
  v_sp_W.z() = std::clamp(v_sp_W.z(), -params_.max_speed_z_mps, params_.max_speed_z_mps);

  const Eigen::Vector3d v_error_W = v_sp_W - state.v_WB_W;
  s_.velocity_integral =
      Clamp(s_.velocity_integral + vel_i.cwiseProduct(v_error_W) * dt_s, params_.vel_i_limit_mps2);
  const Eigen::Vector3d a_sp_W = vel_p.cwiseProduct(v_error_W) + s_.velocity_integral;

  // thrust vector with a tilt limit: keep the vertical part, shorten the horizontal part
  Eigen::Vector3d f_W = airframe_.mass_kg * (a_sp_W + Eigen::Vector3d(0, 0, kGravity_mps2));
  f_W.z() = std::max(f_W.z(), 0.1 * airframe_.mass_kg * kGravity_mps2);
  const double max_horizontal = f_W.z() * std::tan(params_.max_tilt_deg * kDegToRad);
  const double horizontal = f_W.head<2>().norm();
  if (horizontal > max_horizontal) f_W.head<2>() *= max_horizontal / horizontal;

  s_.attitude_setpoint.q_WB = AttitudeFromThrustAndYaw(f_W, setpoint.yaw_rad);
  // collective along the current body z (PX4): no extra thrust while the attitude catches up
  const Eigen::Vector3d z_B_W = state.q_WB * Eigen::Vector3d::UnitZ();
  s_.attitude_setpoint.thrust_n = std::max(0.0, f_W.dot(z_B_W));
  s_.has_attitude_setpoint = true;
}

RotorCommand FlightController::UpdateAttitude(const VehicleState& state, double dt_s) {
  if (!s_.has_attitude_setpoint) return Idle();
  const Eigen::Vector3d att_p = ToVector(params_.att_p);
  const Eigen::Vector3d rate_p = ToVector(params_.rate_p);
  const Eigen::Vector3d rate_i = ToVector(params_.rate_i);
  const Eigen::Vector3d rate_d = ToVector(params_.rate_d);

  // attitude error in B (shortest rotation) -> rate setpoint
  Eigen::Quaterniond q_error = state.q_WB.conjugate() * s_.attitude_setpoint.q_WB;
  if (q_error.w() < 0) q_error.coeffs() *= -1.0;
  Eigen::Vector3d rate_sp_B = 2.0 * att_p.cwiseProduct(q_error.vec());
  const double max_rp = params_.max_rate_rp_dps * kDegToRad;
  const double max_yaw = params_.max_rate_yaw_dps * kDegToRad;
  rate_sp_B.x() = std::clamp(rate_sp_B.x(), -max_rp, max_rp);
  rate_sp_B.y() = std::clamp(rate_sp_B.y(), -max_rp, max_rp);
  rate_sp_B.z() = std::clamp(rate_sp_B.z(), -max_yaw, max_yaw);
  s_.rate_setpoint_B = rate_sp_B;

  // rate PID as angular acceleration, times the inertia, plus gyroscopic compensation
  const Eigen::Vector3d rate_error = rate_sp_B - state.w_WB_B;
  const Eigen::Vector3d rate_derivative = (rate_error - s_.previous_rate_error) / dt_s;
  s_.previous_rate_error = rate_error;
  s_.rate_integral = Clamp(s_.rate_integral + rate_i.cwiseProduct(rate_error) * dt_s, 5.0);
  const Eigen::Vector3d alpha_B =
      rate_p.cwiseProduct(rate_error) + s_.rate_integral + rate_d.cwiseProduct(rate_derivative);
  const Eigen::Matrix3d& J = airframe_.inertia_B_kgm2;
  s_.torque_B = J * alpha_B + state.w_WB_B.cross(J * state.w_WB_B);
  return mixer_.Mix(s_.attitude_setpoint.thrust_n, s_.torque_B);
}

RotorCommand FlightController::Idle() {
  Reset();
  return RotorCommand();
}

}  // namespace tacsim::control
