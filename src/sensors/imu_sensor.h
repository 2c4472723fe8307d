#pragma once
// Kalibr-style discrete IMU noise model (white noise + bias random walk + turn-on bias) on the
// truth's angular rate and specific force, sampled at the IMU rate.

#include <cstdint>

#include "core/rng.h"
#include "core/samples.h"
#include "core/time.h"
#include "core/truth.h"
#include "sensors/sensor_faults.h"
#include "sensors/sensor_params.h"

namespace tacsim::sensors {

/// Which inertial sensor site of the truth an ImuSensor reads.
enum class ImuSite {
  kEndEffector,  ///< EE IMU on the plate: Truth::ee_imu_*, stream kEeImu
  kBody,         ///< flight-controller IMU: Truth::body_imu_*, stream kBodyImu
};

/// At rate f (= rate_hz, samples at ticks 0, P, 2P, ...), per axis and per sample k:
///   y_k = x_k + b_k + sigma_d n_k,   sigma_d = noise_density sqrt(f)
///   b_{k+1} = b_k + sigma_b w_k,     sigma_b = random_walk / sqrt(f)
///   b_0 ~ N(0, turn_on_bias_sigma^2), drawn once at construction/Reset
/// with n, w independent standard normals, for the gyro [rad/s] and the accelerometer [m/s^2]
/// separately. All 12 deviates of a sample are always drawn, so changing one sigma never shifts
/// another's sequence. Output axes are the sensor site's axes.
class ImuSensor {
 public:
  /// Throws std::invalid_argument on negative noise parameters or a rate that does not divide
  /// the physics rate.
  ImuSensor(const ImuParams& params, ImuSite site, int64_t physics_rate_hz, uint64_t seed);

  /// Back to the just-constructed state (stream restarted, turn-on bias redrawn identically).
  void Reset();

  /// Advances one physics tick; returns true and fills `sample` when a sample is produced
  /// (untouched otherwise).
  bool Update(const Truth& truth, Tick tick, ImuSample* sample, const ImuFaults& faults = {});

  const Rate& rate() const { return rate_; }
  ImuSite site() const { return site_; }
  /// Discrete white-noise sigmas per sample [rad/s], [m/s^2].
  double gyro_white_sigma_radps() const { return gyro_white_sigma_; }
  double accel_white_sigma_mps2() const { return accel_white_sigma_; }
  /// Discrete bias random-walk step sigmas per sample [rad/s], [m/s^2].
  double gyro_bias_step_sigma_radps() const { return gyro_bias_step_sigma_; }
  double accel_bias_step_sigma_mps2() const { return accel_bias_step_sigma_; }
  /// Bias that the next sample will carry [rad/s], [m/s^2] (sensor frame).
  const Eigen::Vector3d& gyro_bias_radps() const { return gyro_bias_; }
  const Eigen::Vector3d& accel_bias_mps2() const { return accel_bias_; }

 private:
  ImuParams params_;
  ImuSite site_;
  TickClock clock_;
  Rate rate_;
  uint64_t seed_;
  double gyro_white_sigma_;
  double accel_white_sigma_;
  double gyro_bias_step_sigma_;
  double accel_bias_step_sigma_;

  /// three standard normal deviates of the stream (zeros when the IMU has no noise at all)
  Eigen::Vector3d Draw();

  bool noisy_ = false;  ///< any noise parameter > 0
  RandomStream rng_;
  Eigen::Vector3d gyro_bias_ = Eigen::Vector3d::Zero();
  Eigen::Vector3d accel_bias_ = Eigen::Vector3d::Zero();
};

}  // namespace tacsim::sensors
