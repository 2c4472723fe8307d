#pragma once
// Construction-time checks that turn sensor rates into tick schedules.

#include <cmath>
#include <cstdint>

#include "core/time.h"

namespace tacsim::sensors {

/// Tick clock of a physics rate. Throws std::invalid_argument unless `physics_rate_hz` is positive
/// and divides 1 MHz.
TickClock MakeTickClock(int64_t physics_rate_hz);

/// Periodic schedule (offset 0) of a sensor publishing at `rate_hz` on a `physics_rate_hz` clock.
/// Throws std::invalid_argument naming `what` when the rate does not divide the physics rate.
Rate MakeSensorRate(double rate_hz, int64_t physics_rate_hz, const char* what);

/// Nearest integer, halves rounded up: floor(x + 0.5).
inline int64_t RoundToInt(double x) { return static_cast<int64_t>(std::floor(x + 0.5)); }

}  // namespace tacsim::sensors
