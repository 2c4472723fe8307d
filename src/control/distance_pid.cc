#include "control/distance_pid.h"

#include <algorithm>

#include "core/test_defect.h"

namespace tacsim::control {

DistancePidParams DistancePidParams::FromMission(const MissionParams& mission) {
  DistancePidParams p;
  p.kp = mission.pid_kp;
  p.ki = mission.pid_ki;
  p.kd = mission.pid_kd;
  p.d_setpoint_m = mission.d_setpoint_m;
  p.integral_limit_m = mission.pid_integral_limit_m;
  p.output_limit_m = mission.pid_output_limit_m;
  p.compat_sign = mission.pid_reference_compat_sign;
  p.period_s = 1.0 / mission.planner_rate_hz;
  return p;
}

void DistancePid::Reset() {
  d_m_ = 0.0;
  have_sample_ = false;
  last_t_us_ = 0;
  velocity_mps_[0] = velocity_mps_[1] = 0.0;
  velocity_count_ = 0;
  integral_ms_ = 0.0;
  error_m_ = 0.0;
  offset_m_ = 0.0;
}

void DistancePid::ObserveJoint(const JointSample& joint) {
  d_m_ = joint.d_m;
  if (have_sample_ && joint.t_us == last_t_us_) return;
  have_sample_ = true;
  last_t_us_ = joint.t_us;
  velocity_mps_[1] = velocity_mps_[0];
  velocity_mps_[0] = joint.d_vel_mps;
  velocity_count_ = std::min(velocity_count_ + 1, 2);
}

double DistancePid::mean_velocity_mps() const {
  if (velocity_count_ == 0) return 0.0;
  if (velocity_count_ == 1) return velocity_mps_[0];
  return 0.5 * (velocity_mps_[0] + velocity_mps_[1]);
}

double DistancePid::Update() {
  error_m_ = d_m_ - params_.d_setpoint_m;
  integral_ms_ += error_m_ * params_.period_s;
  if (params_.ki > 0.0) {
    const double bound = params_.integral_limit_m / params_.ki;
    integral_ms_ = std::clamp(integral_ms_, -bound, bound);
  }
  const double proportional_integral = params_.kp * error_m_ + params_.ki * integral_ms_;
  double sign = params_.compat_sign ? 1.0 : -1.0;
  if (core::TestDefectActive(core::TestDefect::kDistancePidSign)) sign = -sign;
  const double u = sign * proportional_integral - params_.kd * mean_velocity_mps();
  offset_m_ = std::clamp(u, -params_.output_limit_m, params_.output_limit_m);
  return offset_m_;
}

}  // namespace tacsim::control
