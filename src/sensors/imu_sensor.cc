#include "sensors/imu_sensor.h"

#include <cmath>
#include <stdexcept>

#include "sensors/sensor_rate.h"
#include "sensors/sensor_rules.h"

namespace tacsim::sensors {
namespace {

Eigen::Vector3d NormalVector(RandomStream* rng) {
  const double x = rng->Normal();
  const double y = rng->Normal();
  const double z = rng->Normal();
  return Eigen::Vector3d(x, y, z);
}

const char* RateName(ImuSite site) {
  return site == ImuSite::kEndEffector ? "sensors.ee_imu.rate_hz" : "sensors.body_imu.rate_hz";
}

}  // namespace

ImuSensor::ImuSensor(const ImuParams& params, ImuSite site, int64_t physics_rate_hz, uint64_t seed)
    : params_(params),
      site_(site),
      clock_(MakeTickClock(physics_rate_hz)),
      rate_(MakeSensorRate(params.rate_hz, physics_rate_hz, RateName(site))),
      seed_(seed) {
  RuleCheck rules(site == ImuSite::kEndEffector ? "sensors.ee_imu." : "sensors.body_imu.");
  CheckRules(params, &rules);
  rules.ThrowIfBroken();
  const double sqrt_f = std::sqrt(params.rate_hz);
  gyro_white_sigma_ = params.gyro_noise_density * sqrt_f;
  accel_white_sigma_ = params.accel_noise_density * sqrt_f;
  gyro_bias_step_sigma_ = params.gyro_random_walk / sqrt_f;
  accel_bias_step_sigma_ = params.accel_random_walk / sqrt_f;
  noisy_ = params.gyro_noise_density > 0.0 || params.gyro_random_walk > 0.0 ||
           params.gyro_turn_on_bias_sigma > 0.0 || params.accel_noise_density > 0.0 ||
           params.accel_random_walk > 0.0 || params.accel_turn_on_bias_sigma > 0.0;
  Reset();
}

void ImuSensor::Reset() {
  rng_ =
      RandomStream(seed_, site_ == ImuSite::kEndEffector ? StreamId::kEeImu : StreamId::kBodyImu);
  gyro_bias_ = params_.gyro_turn_on_bias_sigma * Draw();
  accel_bias_ = params_.accel_turn_on_bias_sigma * Draw();
}

Eigen::Vector3d ImuSensor::Draw() {
  // a noise-free IMU draws nothing: every draw would be multiplied by zero, and the stream is its
  // own
  return noisy_ ? NormalVector(&rng_) : Eigen::Vector3d::Zero();
}

bool ImuSensor::Update(const Truth& truth, Tick tick, ImuSample* sample, const ImuFaults& faults) {
  if (!rate_.Due(tick)) return false;
  const bool ee = site_ == ImuSite::kEndEffector;
  const Eigen::Vector3d& gyro_true = ee ? truth.ee_imu_gyro_radps : truth.body_imu_gyro_radps;
  const Eigen::Vector3d& accel_true = ee ? truth.ee_imu_accel_mps2 : truth.body_imu_accel_mps2;
  // fixed draw order: gyro white, accel white, gyro bias step, accel bias step
  const Eigen::Vector3d gyro_white = gyro_white_sigma_ * Draw();
  const Eigen::Vector3d accel_white = accel_white_sigma_ * Draw();
  const Eigen::Vector3d gyro_meas = gyro_true + gyro_bias_ + gyro_white;
  const Eigen::Vector3d accel_meas = accel_true + accel_bias_ + accel_white;
  gyro_bias_ += gyro_bias_step_sigma_ * Draw();
  accel_bias_ += accel_bias_step_sigma_ * Draw();

  // a lost sample was still measured: the noise processes advance regardless
  if (faults.drop_sample) return false;
  sample->t_us = clock_.ToMicros(tick);
  sample->gyro_radps = gyro_meas;
  sample->accel_mps2 = accel_meas;
  return true;
}

}  // namespace tacsim::sensors
