#pragma once
// Integer time: the physics tick is the clock; sample times are integer microseconds derived from
// the tick (never summed), so long runs do not drift and runs are bit-reproducible.

#include <cstdint>

namespace tacsim {

/// Physics tick index (0 at the start of the run).
using Tick = int64_t;

/// Converts between ticks and microseconds for a physics rate that divides 1 MHz.
struct TickClock {
  int64_t dt_us = 1000;  ///< physics step [us]

  int64_t ToMicros(Tick tick) const { return tick * dt_us; }
  double ToSeconds(Tick tick) const { return 1e-6 * static_cast<double>(tick * dt_us); }
  double dt_s() const { return 1e-6 * static_cast<double>(dt_us); }
  int64_t rate_hz() const { return 1000000 / dt_us; }
  /// First tick at or after `t_us`.
  Tick TickAtOrAfter(int64_t t_us) const { return (t_us + dt_us - 1) / dt_us; }
};

/// A periodic task on the tick clock: due at offset, offset + period, offset + 2 period, ...
struct Rate {
  int64_t period_ticks = 1;  ///< > 0
  int64_t offset_ticks = 0;  ///< >= 0

  bool Due(Tick tick) const {
    return tick >= offset_ticks && (tick - offset_ticks) % period_ticks == 0;
  }
  /// Index of the sample taken at a due tick.
  int64_t SampleIndex(Tick tick) const { return (tick - offset_ticks) / period_ticks; }
};

/// Period in ticks of `rate_hz` at `physics_rate_hz`, or 0 when the rate does not divide the
/// physics rate (a scenario error).
inline int64_t PeriodTicks(double rate_hz, int64_t physics_rate_hz) {
  if (!(rate_hz > 0)) return 0;
  const double period = static_cast<double>(physics_rate_hz) / rate_hz;
  const auto rounded = static_cast<int64_t>(period + 0.5);
  if (rounded < 1) return 0;
  const double rebuilt = static_cast<double>(physics_rate_hz) / static_cast<double>(rounded);
  return (rebuilt - rate_hz) * (rebuilt - rate_hz) < 1e-18 * rate_hz * rate_hz ? rounded : 0;
}

/// An asynchronous stream whose rate need not divide the physics rate (motion capture): sample k
/// is stamped at the exact time k / rate_hz (rounded to whole microseconds) and becomes visible at
/// the first tick at or after that time.
struct AsyncRate {
  double rate_hz = 120.0;

  int64_t StampMicros(int64_t k) const {
    return static_cast<int64_t>(static_cast<double>(k) * 1e6 / rate_hz + 0.5);
  }
};

}  // namespace tacsim
