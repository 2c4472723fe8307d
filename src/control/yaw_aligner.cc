#include "control/yaw_aligner.h"

#include <cmath>

#include "core/test_defect.h"

namespace tacsim::control {

void YawAligner::Reset(double gamma_des_rad) {
  gamma_des_rad_ = gamma_des_rad;
  last_increment_rad_ = 0.0;
}

double YawAligner::Increment(double theta_rad) const {
  // a bad reading (NaN) must not turn the vehicle
  if (!std::isfinite(theta_rad) || std::abs(theta_rad) < params_.band_rad) return 0.0;
  double sign = theta_rad > 0.0 ? 1.0 : -1.0;
  if (core::TestDefectActive(core::TestDefect::kYawAlignerSign)) sign = -sign;
  return params_.rate_radps * params_.period_s * sign;
}

double YawAligner::Step(double theta_rad) {
  last_increment_rad_ = Increment(theta_rad);
  gamma_des_rad_ += last_increment_rad_;
  return gamma_des_rad_;
}

}  // namespace tacsim::control
