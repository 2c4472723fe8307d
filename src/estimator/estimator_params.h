#pragma once
// Tactile odometry parameters (the scenario's `estimator:` section).

#include <array>
#include <string>

#include "core/kinematics.h"
#include "core/named_values.h"
#include "estimator/tactile_inertial_params.h"

namespace tacsim::estimator {

// Name tables (core/named_values.h) of the enum-like strings below: the scenario validation,
// `tacsim keys` and the code that interprets the strings read these rows. The docs are those
// `tacsim keys` shows after each name.

/// `estimator.tilt_source`: the attitude of phi and theta_IMU in eq 1.
enum class TiltSourceMode { kEeImu, kBodyImu };
inline constexpr std::array<NamedValue<TiltSourceMode>, 2> kTiltSources = {{
    {TiltSourceMode::kEeImu, "ee_imu", "paper"},
    {TiltSourceMode::kBodyImu, "body_imu", ""},
}};
static_assert(RowsAreIndexed(kTiltSources), "kTiltSources: one row per TiltSourceMode");

/// `estimator.attitude_pairing`: the EE attitude paired with a trackball increment in eqs 3-4.
enum class AttitudePairing { kHeld, kWindowMean };
inline constexpr std::array<NamedValue<AttitudePairing>, 2> kAttitudePairings = {{
    {AttitudePairing::kHeld, "held", "paper, the latest sample"},
    {AttitudePairing::kWindowMean, "window_mean", "the mean since the previous trackball sample"},
}};
static_assert(RowsAreIndexed(kAttitudePairings), "kAttitudePairings: one row per AttitudePairing");

/// `estimator.fusion`: the odometry source.
enum class FusionMode { kNone, kDualBall };
inline constexpr std::array<NamedValue<FusionMode>, 2> kFusionModes = {{
    {FusionMode::kNone, "none", "paper, X19 only"},
    {FusionMode::kDualBall, "dual_ball", "X19 and X13 with slip detection"},
}};
static_assert(RowsAreIndexed(kFusionModes), "kFusionModes: one row per FusionMode");

struct EstimatorParams {
  double k_scale = 1.0;         ///< k = k_scale * pi * D / N (paper calibrated 1.04)
  double phi_offset_deg = 0.0;  ///< added to phi_IMU (paper calibrated 1 deg)
  int median_window = 1;        ///< 1 = off, 3 = the paper's 3-sample median
  // a scenario file without these keys takes the sensor's (src/scenario/hardware_mirror.h)
  double ball_diameter_m = 0.019;
  int counts_per_rev = 425;
  /// With median_window > 1: an increment within this many counts of its window's median is
  /// kept as measured (a Hampel-style spike gate), so count quantisation is not biased; 0 = the
  /// pure median (paper). The pure median of 20 Hz integer increments over-/under-reads a smooth
  /// path by up to ~1 % depending on the speed.
  int median_spike_counts = 0;
  /// Rotation applied to the arm in eq 5: true (paper) = the full R_SB of eq 1, including the
  /// IMU pitch and roll; false = the yaw Rz(-theta) only (arm assumed level in S).
  bool ik_use_tilt = true;
  /// Source of phi_IMU and theta_IMU in eq 1: "ee_imu" (paper: the plate IMU, same as eq 4) or
  /// "body_imu" (flight-controller attitude, an option of ours). Eq 4 always uses the
  /// EE IMU.
  std::string tilt_source = "ee_imu";
  /// Eqs 3-4 with the plate's tilt: false (paper) = the sensor axes lie in the wall
  /// plane, p_SO += Ry(phi) k m; true = the ball's rolling axis is solved in the wall plane from
  /// the EE IMU's roll phi and pitch theta (pushing pitches the plate a few degrees, and the
  /// sensor sees only cos(theta) of the rolling about the wall's vertical).
  bool tilt_compensation = false;
  /// Which EE attitude eqs 3-4 pair with a trackball increment: "held" (paper) = the
  /// latest sample at the trackball sample's time, the end of the 50 ms the increment rolled over;
  /// "window_mean" = the mean of the EE attitude samples received since the previous trackball
  /// sample (phi and theta_IMU), i.e. the attitude at the middle of the increment. The vehicle
  /// rolls about the wall normal in step with the 20 Hz planner, so the end-of-window heading is
  /// biased against the travel (measured: 0.5-0.7 mm per metre of vertical drift on the paper
  /// sets with noise-free sensors, docs/results/dual-ball-and-tilt.md). Eq 1 keeps the held
  /// attitude.
  std::string attitude_pairing = "held";
  /// Odometry source: "none" (paper: the X19 alone) or "dual_ball" (X19 and X13
  /// compared every trackball sample, the fused increment from the ball that did not slip;
  /// src/estimator/slip_detector.h).
  std::string fusion = "none";
  // second ball (X13), used with fusion = dual_ball; unset: sensors.trackball.second_*
  double second_ball_diameter_m = 0.013;
  int second_counts_per_rev = 300;
  int second_sign_x = 1;            ///< X13 count axis against x_O: +1 or -1 (mounting)
  int second_sign_z = 1;            ///< X13 count axis against z_O: +1 or -1
  double slip_margin_counts = 3.0;  ///< detector: absolute tolerance [counts of the coarser ball]
  double slip_ratio = 0.02;         ///< detector: relative tolerance (share of the longer travel)
  /// detector: travel-noise tolerance [m/sqrt(m)]; 0.003 = 1.5 sigma of the paper sets' noise
  /// (0.004 = 2 sigma missed slides of 0.75-0.9 mm: recall 0.907 on scenarios/dual_ball,
  /// docs/results/dual-ball-and-tilt.md)
  double slip_noise_m_per_sqrtm = 0.003;
  /// The tactile-inertial estimator of mission.feedback: tactile.
  TactileInertialParams inertial;
  EeGeometry geometry;

  template <typename A>
  void Serialize(A* a) {
    a->Visit("k_scale", &k_scale, "trackball constant scale, k = k_scale * pi * D / N");
    a->Visit("phi_offset_deg", &phi_offset_deg, "EE-IMU heading offset correction [deg]");
    a->Visit("median_window", &median_window, "median filter window on the increments (1 = off)");
    a->Visit("ball_diameter_m", &ball_diameter_m,
             "trackball diameter D assumed onboard [m] (unset: sensors.trackball.ball_diameter_m)");
    a->Visit("counts_per_rev", &counts_per_rev,
             "trackball counts per revolution N onboard (unset: sensors.trackball.counts_per_rev)");
    a->Visit("median_spike_counts", &median_spike_counts,
             "keep an increment within this many counts of the median as measured (0 = pure "
             "median)");
    a->Visit("ik_use_tilt", &ik_use_tilt,
             "eq 5 rotates the arm by the full R_SB of eq 1 (true, paper) or by Rz(-theta) only");
    static const std::string kTiltSourceDoc =
        "attitude source of phi and theta_IMU in eq 1: " + JoinNamesWithDocs(kTiltSources);
    static const std::string kAttitudePairingDoc =
        "EE attitude paired with a trackball increment in eqs 3-4: " +
        JoinNamesWithDocs(kAttitudePairings);
    static const std::string kFusionDoc = "odometry source: " + JoinNamesWithDocs(kFusionModes);
    a->Visit("tilt_source", &tilt_source, kTiltSourceDoc.c_str());
    a->Visit("tilt_compensation", &tilt_compensation,
             "project the ball travel onto the wall plane with the EE IMU roll and pitch (true) "
             "or take the sensor axes as the wall's (false, paper)");
    a->Visit("attitude_pairing", &attitude_pairing, kAttitudePairingDoc.c_str());
    a->Visit("fusion", &fusion, kFusionDoc.c_str());
    a->Visit("second_ball_diameter_m", &second_ball_diameter_m,
             "X13 diameter assumed onboard [m] (unset: sensors.trackball.second_ball_diameter_m)");
    a->Visit("second_counts_per_rev", &second_counts_per_rev,
             "X13 counts per revolution onboard (unset: sensors.trackball.second_counts_per_rev)");
    a->Visit("second_sign_x", &second_sign_x, "X13 count axis sign against x_O: 1 | -1");
    a->Visit("second_sign_z", &second_sign_z, "X13 count axis sign against z_O: 1 | -1");
    a->Visit("slip_margin_counts", &slip_margin_counts,
             "dual_ball slip detector: absolute tolerance [counts of the coarser ball]");
    a->Visit("slip_ratio", &slip_ratio,
             "dual_ball slip detector: relative tolerance (share of the longer travel, 0..1)");
    a->Visit("slip_noise_m_per_sqrtm", &slip_noise_m_per_sqrtm,
             "dual_ball slip detector: travel-noise tolerance, times sqrt(2 x travel) [m/sqrt(m)]");
    a->Visit("inertial", &inertial,
             "tactile-inertial state estimator of mission.feedback: tactile");
  }
};

}  // namespace tacsim::estimator
