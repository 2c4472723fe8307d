#include "sensors/sensor_rate.h"

#include <stdexcept>
#include <string>

namespace tacsim::sensors {

TickClock MakeTickClock(int64_t physics_rate_hz) {
  if (physics_rate_hz <= 0 || 1000000 % physics_rate_hz != 0) {
    throw std::invalid_argument("physics rate " + std::to_string(physics_rate_hz) +
                                " Hz must be positive and divide 1000000");
  }
  TickClock clock;
  clock.dt_us = 1000000 / physics_rate_hz;
  return clock;
}

Rate MakeSensorRate(double rate_hz, int64_t physics_rate_hz, const char* what) {
  const int64_t period = PeriodTicks(rate_hz, physics_rate_hz);
  if (period <= 0) {
    throw std::invalid_argument(std::string(what) + ": rate " + std::to_string(rate_hz) +
                                " Hz does not divide the physics rate " +
                                std::to_string(physics_rate_hz) + " Hz");
  }
  Rate rate;
  rate.period_ticks = period;
  rate.offset_ticks = 0;
  return rate;
}

}  // namespace tacsim::sensors
