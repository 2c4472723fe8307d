#include "sensors/sensor_rules.h"

namespace tacsim::sensors {

void CheckRules(const TrackballParams& p, RuleCheck* r) {
  r->Positive("counts_per_rev", p.counts_per_rev);
  r->Positive("ball_diameter_m", p.ball_diameter_m);
  r->Positive("second_counts_per_rev", p.second_counts_per_rev);
  r->Positive("second_ball_diameter_m", p.second_ball_diameter_m);
  r->NonNegative("max_speed_mps", p.max_speed_mps);
  r->NonNegative("travel_noise_m_per_sqrtm", p.travel_noise_m_per_sqrtm);
  r->Positive("scale_factor", p.scale_factor);
  r->Positive("packet_rate_hz", p.packet_rate_hz);  // its own clock, not the physics'
}

void CheckRules(const ImuParams& p, RuleCheck* r) {
  r->NonNegative("gyro_noise_density", p.gyro_noise_density);
  r->NonNegative("gyro_random_walk", p.gyro_random_walk);
  r->NonNegative("gyro_turn_on_bias_sigma", p.gyro_turn_on_bias_sigma);
  r->NonNegative("accel_noise_density", p.accel_noise_density);
  r->NonNegative("accel_random_walk", p.accel_random_walk);
  r->NonNegative("accel_turn_on_bias_sigma", p.accel_turn_on_bias_sigma);
  r->NonNegative("filter_gain", p.filter_gain);
  r->NonNegative("filter_bias_gain", p.filter_bias_gain);
}

void CheckRules(const MocapParams& p, RuleCheck* r) {
  // asynchronous to the physics clock, so any positive rate up to what the clock can resolve
  r->Positive("rate_hz", p.rate_hz);
  r->Require(!(p.rate_hz > 1e6), "rate_hz", "must be <= 1e6 Hz");
  r->NonNegative("latency_s", p.latency_s);
  r->NonNegative("position_noise_m", p.position_noise_m);
  r->NonNegative("angle_noise_deg", p.angle_noise_deg);
}

void CheckRules(const SensorParams& p, RuleCheck* r) {
  r->Nested("trackball.", p.trackball);
  r->Nested("ee_imu.", p.ee_imu);
  r->Nested("body_imu.", p.body_imu);
  r->Nested("mocap.", p.mocap);
}

}  // namespace tacsim::sensors
