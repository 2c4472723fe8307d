#include "sensors/joint_encoder_sensor.h"

#include <algorithm>
#include <cmath>
#include <stdexcept>

#include "core/rotation.h"
#include "sensors/sensor_rate.h"

namespace tacsim::sensors {

JointEncoderSensor::JointEncoderSensor(const EncoderParams& params, int64_t physics_rate_hz,
                                       uint64_t seed)
    : params_(params),
      clock_(MakeTickClock(physics_rate_hz)),
      rate_(MakeSensorRate(params.rate_hz, physics_rate_hz, "sensors.encoders.rate_hz")),
      seed_(seed) {
  if (params.rotary_counts_per_rev <= 0 || params.pot_bits <= 0 || params.pot_bits > 30 ||
      !(params.pot_full_scale_m > 0.0)) {
    throw std::invalid_argument(
        "sensors.encoders: counts per rev, pot bits (1..30) and full scale must be > 0");
  }
  if (params.rotary_noise_counts < 0.0 || params.pot_noise_lsb < 0.0) {
    throw std::invalid_argument("sensors.encoders: noise must be >= 0");
  }
  pot_max_counts_ = (int64_t{1} << params.pot_bits) - 1;
  if (params.pot_zero_counts < 0 || params.pot_zero_counts > pot_max_counts_) {
    throw std::invalid_argument("sensors.encoders.pot_zero_counts must be in [0, 2^pot_bits - 1]");
  }
  pot_lsb_m_ = params.pot_full_scale_m / static_cast<double>(int64_t{1} << params.pot_bits);
  period_s_ = static_cast<double>(rate_.period_ticks) * clock_.dt_s();
  Reset();
}

void JointEncoderSensor::Reset() {
  rotary_rng_ = RandomStream(seed_, StreamId::kRotaryEncoder);
  pot_rng_ = RandomStream(seed_, StreamId::kPotentiometer);
  const int64_t n = params_.rotary_counts_per_rev;
  rotary_zero_ = ((params_.rotary_zero_offset_counts % n) + n) % n;
  booted_ = false;
  pot_boot_ = 0;
  has_prev_ = false;
  prev_d_m_ = prev_theta_rad_ = 0.0;
}

double JointEncoderSensor::rotary_resolution_rad() const {
  return 2.0 * kPi / static_cast<double>(params_.rotary_counts_per_rev);
}

int64_t JointEncoderSensor::ReadRotaryRaw(double theta_rad) {
  const int64_t n = params_.rotary_counts_per_rev;
  const double counts =
      theta_rad / rotary_resolution_rad() + params_.rotary_noise_counts * rotary_rng_.Normal();
  const int64_t raw = params_.rotary_zero_offset_counts + RoundToInt(counts);
  return ((raw % n) + n) % n;
}

int64_t JointEncoderSensor::ReadPotAdc(double d_m) {
  const double compression_m = -d_m;
  const double counts = compression_m / pot_lsb_m_ + params_.pot_noise_lsb * pot_rng_.Normal();
  return std::clamp<int64_t>(params_.pot_zero_counts + RoundToInt(counts), 0, pot_max_counts_);
}

void JointEncoderSensor::ZeroRotary(const Truth& truth) {
  rotary_zero_ = ReadRotaryRaw(truth.theta_rad);
}

bool JointEncoderSensor::Update(const Truth& truth, Tick tick, JointSample* sample,
                                const JointFaults& faults) {
  if (!booted_) {
    // the firmware takes the potentiometer zero at boot
    pot_boot_ = ReadPotAdc(truth.d_m);
    booted_ = true;
  }
  if (!rate_.Due(tick)) return false;

  // the read always happens (and draws its noise); a failed read returns raw 0
  const int64_t raw_read = ReadRotaryRaw(truth.theta_rad);
  const int64_t raw = faults.rotary_read_failure ? 0 : raw_read;
  const double theta_rad =
      WrapAngle(static_cast<double>(raw - rotary_zero_) * rotary_resolution_rad());
  const int64_t adc = ReadPotAdc(truth.d_m);
  const double d_m = -static_cast<double>(adc - pot_boot_) * pot_lsb_m_;

  // the Teensy differentiates between its own consecutive publishes, lost in transport or not
  const double d_vel_mps = has_prev_ ? (d_m - prev_d_m_) / period_s_ : 0.0;
  const double theta_vel_radps =
      has_prev_ ? WrapAngle(theta_rad - prev_theta_rad_) / period_s_ : 0.0;
  prev_d_m_ = d_m;
  prev_theta_rad_ = theta_rad;
  has_prev_ = true;

  if (faults.drop_sample) return false;
  sample->t_us = clock_.ToMicros(tick);
  sample->d_m = d_m;
  sample->d_vel_mps = d_vel_mps;
  sample->theta_rad = theta_rad;
  sample->theta_vel_radps = theta_vel_radps;
  return true;
}

}  // namespace tacsim::sensors
