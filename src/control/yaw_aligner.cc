#include "control/yaw_aligner.h"

#include <cmath>

#include "core/test_defect.h"

namespace tacsim::control {

void YawAligner::Reset(double gamma_des_rad) {
  s_ = State{};
  s_.gamma_des_rad = gamma_des_rad;
}

double YawAligner::Increment(double theta_rad) const {
  // a bad reading (NaN) must not turn the vehicle
  if (!std::isfinite(theta_rad) || std::abs(theta_rad) < params_.band_rad) return 0.0;
  double sign = theta_rad > 0.0 ? 1.0 : -1.0;
  if (core::TestDefectActive(core::TestDefect::kYawAlignerSign)) sign = -sign;
  return params_.rate_radps * params_.period_s * sign;
}

double YawAligner::Step(double theta_rad) {
  s_.last_increment_rad = Increment(theta_rad);
  s_.gamma_des_rad += s_.last_increment_rad;
  return s_.gamma_des_rad;
}

}  // namespace tacsim::control
