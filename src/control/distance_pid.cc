#include "control/distance_pid.h"

#include <algorithm>

#include "core/test_defect.h"

namespace tacsim::control {

void DistancePid::Reset() { s_ = State{}; }

void DistancePid::ObserveJoint(const JointSample& joint) {
  s_.d_m = joint.d_m;
  if (s_.have_sample && joint.t_us == s_.last_t_us) return;
  s_.have_sample = true;
  s_.last_t_us = joint.t_us;
  s_.velocity_mps[1] = s_.velocity_mps[0];
  s_.velocity_mps[0] = joint.d_vel_mps;
  s_.velocity_count = std::min(s_.velocity_count + 1, 2);
}

double DistancePid::mean_velocity_mps() const {
  if (s_.velocity_count == 0) return 0.0;
  if (s_.velocity_count == 1) return s_.velocity_mps[0];
  return 0.5 * (s_.velocity_mps[0] + s_.velocity_mps[1]);
}

double DistancePid::Update() {
  s_.error_m = s_.d_m - params_.d_setpoint_m;
  s_.integral_ms += s_.error_m * params_.period_s;
  if (params_.ki > 0.0) {
    const double bound = params_.integral_limit_m / params_.ki;
    s_.integral_ms = std::clamp(s_.integral_ms, -bound, bound);
  }
  const double proportional_integral = params_.kp * s_.error_m + params_.ki * s_.integral_ms;
  double sign = params_.compat_sign ? 1.0 : -1.0;
  if (core::TestDefectActive(core::TestDefect::kDistancePidSign)) sign = -sign;
  const double u = sign * proportional_integral - params_.kd * mean_velocity_mps();
  s_.offset_m = std::clamp(u, -params_.output_limit_m, params_.output_limit_m);
  return s_.offset_m;
}

}  // namespace tacsim::control
