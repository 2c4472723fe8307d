#pragma once
// What the tactile odometry publishes on every trackball sample (paper Fig. 3 outputs plus the
// diagnostics the logs and the metrics need).

#include <Eigen/Core>
#include <cstdint>

#include "estimator/slip_detector.h"

namespace tacsim::estimator {

/// Contact phase of the estimator, driven by the controller's StartContact / StopContact.
enum class ContactPhase {
  kBeforeContact,  ///< no stable contact yet: nothing is integrated
  kInContact,      ///< integrating eqs 2-4
  kContactLost,    ///< estimate kept but not updated; a new StartContact resumes integration
};

/// One estimator output, stamped with the trackball sample that produced it. All positions are
/// in the wall frame S (origin = TCP at t_c, y = outward wall normal, z up, x = left seen from the
/// UAV) and in metres.
/// What the odometry has counted since Reset; its state keeps them, each output a copy.
struct OdometryCounts {
  int64_t trackball_samples_integrated = 0;  ///< samples whose increment entered eq 3
  int64_t trackball_samples_dropped = 0;     ///< baselines, samples before t_c or during a loss
  int64_t joint_samples = 0;                 ///< joint samples received since Reset
  int64_t ee_attitude_samples = 0;           ///< EE-IMU attitude samples received since Reset
  int64_t body_attitude_samples = 0;         ///< body attitude samples received since Reset
  int contact_losses = 0;                    ///< StopContact calls that ended a contact
};

struct EstimatorOutput {
  int64_t t_us = 0;  ///< time of the trackball sample [us]
  /// The pose is current: in contact at t_us, and at least one EE attitude and one joint sample
  /// have been received (and one body attitude when tilt_source = body_imu).
  bool valid = false;
  ContactPhase phase = ContactPhase::kBeforeContact;  ///< phase at the time of this output
  int64_t t_contact_us = -1;  ///< latched t_c (first stable contact) [us]; -1 before contact

  // pose estimate
  Eigen::Vector3d p_SO = Eigen::Vector3d::Zero();      ///< TCP in S, eqs 3-4 [m]; y = 0 always
  Eigen::Matrix3d R_SB = Eigen::Matrix3d::Identity();  ///< body orientation in S, eq 1
  double yaw_SB_rad = 0.0;                             ///< gamma_SB = -theta, in [-pi, pi) [rad]
  Eigen::Vector3d p_SB = Eigen::Vector3d::Zero();      ///< body origin in S, eq 5 [m]

  // inputs used for this output (zero-order held values)
  double heading_rad = 0.0;     ///< phi_IMU + phi_offset paired with the integrated increment, eq 4
  double tilt_phi_rad = 0.0;    ///< phi_IMU of eq 1 (rotation about y) [rad]
  double tilt_theta_rad = 0.0;  ///< theta_IMU of eq 1 (rotation about x) [rad]
  double d_m = 0.0;             ///< linear joint, <= 0 in compression [m]
  double theta_rad = 0.0;       ///< revolute joint, R_BE = Rz(theta) [rad]

  // increments of this sample
  int64_t m_raw_x = 0;  ///< cumulative count difference to the previous sample along x_O [counts]
  int64_t m_raw_z = 0;  ///< same along z_O [counts]
  int64_t m_x = 0;      ///< increment integrated by eq 2 after the median, x_O [counts]
  int64_t m_z = 0;      ///< same along z_O [counts]
  Eigen::Vector3d dp_SO = Eigen::Vector3d::Zero();  ///< change of p_SO in this call [m]
  double path_length_m = 0.0;  ///< sum of |dp_SO| since t_c: the odometry path length [m]

  // dual-ball fusion (fusion = dual_ball; defaults otherwise)
  SlipFlag slip = SlipFlag::kNone;  ///< suspected ball of this sample (integrated samples only)
  int64_t m_raw_x13_x = 0;  ///< X13 count difference to the previous sample, its x axis [counts]
  int64_t m_raw_x13_z = 0;  ///< same, its z axis [counts]
  double slip_tolerance_m = 0.0;  ///< the detector's tolerance on this sample [m]

  // bookkeeping
  OdometryCounts counts;
  int64_t joint_age_us = -1;     ///< t_us minus the held joint sample's time; -1 when none [us]
  int64_t attitude_age_us = -1;  ///< t_us minus the held EE attitude's time; -1 when none [us]
};

}  // namespace tacsim::estimator
