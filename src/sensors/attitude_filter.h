#pragma once
// Attitude filter of an IMU (the onboard imu_filter_madgwick stand-in) and the gravity-referenced
// angles phi and theta the estimator uses.

#include <Eigen/Core>
#include <Eigen/Geometry>

#include "core/samples.h"
#include "sensors/sensor_params.h"

namespace tacsim::sensors {

/// Gravity-referenced tilt angles of a sensor frame I.
struct GravityAngles {
  double phi_rad = 0.0;  ///< rotation about the sensor's own y axis (the wall normal on the plate)
  double theta_rad = 0.0;  ///< rotation about x
};

/// Angles from the 'up' direction f = R_WI^T e_z expressed in the sensor frame (what an
/// accelerometer at rest measures; need not be normalised):
///   phi = atan2(-f_x, f_z),  theta = atan2(f_y, hypot(f_x, f_z)).
/// They are exact for R_WI = Rz(psi) Rx(theta) Ry(phi) with |theta| < 90 deg: phi is the innermost
/// rotation, about the sensor's own y axis, over the full (-180, 180] deg range, and the heading
/// psi never enters (no Euler-branch ambiguity, unlike the authors' eulerAngles(2,1,0) in the
/// authors' code 1). For R_WI = Ry(phi) this returns phi; for R_WI = Rx(theta) it returns theta.
GravityAngles GravityAnglesFromUp(const Eigen::Vector3d& up_I);

/// GravityAnglesFromUp of q_WI's up direction R_WI^T e_z.
GravityAngles GravityAnglesOf(const Eigen::Quaterniond& q_WI);

/// Adds `phi_bias_rad` to the sample's phi by rotating q_WI about its own y axis
/// (q_WI <- q_WI * Ry(bias)), so q_WI, phi and theta stay consistent.
void ApplyPhiBias(double phi_bias_rad, AttitudeSample* sample);

/// Mahony complementary filter on SO(3) (Mahony, Hamel, Pflimlin 2008) without magnetometer:
///   e     = a_hat x v_hat            (a_hat measured, v_hat = R_WI^T e_z estimated up, sensor
///   frame) b_hat <- b_hat - Ki e dt         (gyro-bias estimate, only when Ki > 0) w     = gyro -
///   b_hat + Kp e q_WI  <- q_WI * Exp(w dt)
/// Kp = ImuParams::filter_gain [1/s] is the inverse time constant with which the tilt follows the
/// accelerometer (small = trust the gyro; accelerations of the plate leak in less). Ki =
/// filter_bias_gain [1/s^2]; Ki ~ Kp^2 / 4 is critically damped. dt comes from consecutive sample
/// stamps, so dropped samples are bridged. The first sample with a non-zero accelerometer reading
/// initialises q_WI as the smallest rotation that maps the measured up direction onto e_z (heading
/// arbitrary: 0 for a level start). Heading is unobservable and only integrates the gyro.
class AttitudeFilter {
 public:
  AttitudeFilter(double gain_p_per_s, double gain_i_per_s2);
  explicit AttitudeFilter(const ImuParams& params)
      : AttitudeFilter(params.filter_gain, params.filter_bias_gain) {}

  /// Forgets the state; the next sample initialises again.
  void Reset();

  /// Feeds one IMU sample; returns true and fills `attitude` (stamped with the IMU time) once the
  /// filter is initialised.
  bool Update(const ImuSample& imu, AttitudeSample* attitude);

  bool initialized() const { return initialized_; }
  const Eigen::Quaterniond& q_WI() const { return q_WI_; }
  /// Gyro-bias estimate, sensor frame [rad/s] (zero while Ki = 0).
  const Eigen::Vector3d& gyro_bias_estimate_radps() const { return gyro_bias_; }

 private:
  double kp_;
  double ki_;
  bool initialized_ = false;
  int64_t last_t_us_ = 0;
  Eigen::Quaterniond q_WI_ = Eigen::Quaterniond::Identity();
  Eigen::Vector3d gyro_bias_ = Eigen::Vector3d::Zero();
};

}  // namespace tacsim::sensors
