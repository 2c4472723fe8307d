#include "faults/slip_duty_cycle.h"

#include <algorithm>
#include <cmath>

namespace tacsim::faults {

SlipDutyCycle::SlipDutyCycle(double severity, int64_t physics_rate_hz) {
  period_ticks_ =
      std::max<Tick>(1, std::llround(kSlipPeriodS * static_cast<double>(physics_rate_hz)));
  const double s = std::clamp(severity, 0.0, 1.0);
  lost_ticks_ = std::llround(s * static_cast<double>(period_ticks_));
}

}  // namespace tacsim::faults
