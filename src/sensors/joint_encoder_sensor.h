#pragma once
// Teensy joint-state message: absolute rotary encoder (smart servo used as a sensor) for theta and
// a 10-bit linear potentiometer for d, published together with finite-difference velocities.

#include <cstdint>

#include "core/rng.h"
#include "core/samples.h"
#include "core/time.h"
#include "core/truth.h"
#include "sensors/sensor_faults.h"
#include "sensors/sensor_params.h"

namespace tacsim::sensors {

/// Rotary: raw = (rotary_zero_offset_counts + round(theta N / 2pi)) mod N with N = 4096 counts/rev,
/// theta_meas = wrap(2pi (raw - zero) / N). The zero starts at the firmware value
/// rotary_zero_offset_counts and is re-taken by ZeroRotary (the sim calls it at take-off).
///
/// Potentiometer: ADC = clamp(pot_zero_counts + round(c / LSB), 0, 2^bits - 1) with c = -d the
/// compression and LSB = pot_full_scale_m / 2^bits (0.0586 mm); the first Update after construction
/// or Reset is the boot reading ADC_boot, and d_meas = -(ADC - ADC_boot) LSB.
///
/// Velocities are finite differences between consecutive publishes (the theta difference wrapped);
/// the first published sample has zero velocities. Samples are published at rate_hz (ticks 0, P,
/// 2P, ...).
class JointEncoderSensor {
 public:
  /// Throws std::invalid_argument on bad parameters or a rate that does not divide the physics
  /// rate.
  JointEncoderSensor(const EncoderParams& params, int64_t physics_rate_hz, uint64_t seed);

  /// Reboot: the potentiometer zero is re-taken at the next Update, the rotary zero returns to the
  /// firmware value, velocities restart, random streams restart.
  void Reset();

  /// Takes the rotary zero at the current true angle (one read), so theta_meas is 0 here.
  void ZeroRotary(const Truth& truth);

  /// Advances one physics tick; returns true and fills `sample` when a message is published
  /// (untouched otherwise).
  bool Update(const Truth& truth, Tick tick, JointSample* sample, const JointFaults& faults = {});

  const Rate& rate() const { return rate_; }
  /// Rotary resolution 2pi / N [rad] (0.0879 deg).
  double rotary_resolution_rad() const;
  /// Potentiometer resolution full_scale / 2^bits [m] (0.0586 mm).
  double pot_resolution_m() const { return pot_lsb_m_; }
  /// Current rotary zero [count].
  int64_t rotary_zero_counts() const { return rotary_zero_; }

 private:
  int64_t ReadRotaryRaw(double theta_rad);
  int64_t ReadPotAdc(double d_m);

  EncoderParams params_;
  TickClock clock_;
  Rate rate_;
  uint64_t seed_;
  double pot_lsb_m_;
  double period_s_;
  int64_t pot_max_counts_;

  RandomStream rotary_rng_;
  RandomStream pot_rng_;
  int64_t rotary_zero_ = 0;
  bool booted_ = false;
  int64_t pot_boot_ = 0;
  bool has_prev_ = false;
  double prev_d_m_ = 0.0;
  double prev_theta_rad_ = 0.0;
};

}  // namespace tacsim::sensors
