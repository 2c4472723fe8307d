#pragma once
// Tactile odometry parameters (the scenario's `estimator:` section). The fields are documented by
// their Visit strings (`tacsim keys`).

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
    {TiltSourceMode::kEeImu, "ee_imu", "paper, the plate IMU; eq 4 always uses it"},
    {TiltSourceMode::kBodyImu, "body_imu", "the flight controller's attitude"},
}};
static_assert(RowsAreIndexed(kTiltSources), "kTiltSources: one row per TiltSourceMode");

/// `estimator.attitude_pairing`: the EE attitude paired with a trackball increment in eqs 3-4.
enum class AttitudePairing { kHeld, kWindowMean };
inline constexpr std::array<NamedValue<AttitudePairing>, 2> kAttitudePairings = {{
    {AttitudePairing::kHeld, "held", "paper, the latest sample: the increment's end; eq 1 always"},
    {AttitudePairing::kWindowMean, "window_mean",
     "the mean since the previous trackball sample: the increment's middle; the held heading "
     "lags the 20 Hz roll, 0.5-0.7 mm/m of drift, docs/results/dual-ball-and-tilt.md"},
}};
static_assert(RowsAreIndexed(kAttitudePairings), "kAttitudePairings: one row per AttitudePairing");

/// `estimator.fusion`: the odometry source.
enum class FusionMode { kNone, kDualBall };
inline constexpr std::array<NamedValue<FusionMode>, 2> kFusionModes = {{
    {FusionMode::kNone, "none", "paper, X19 only"},
    {FusionMode::kDualBall, "dual_ball",
     "X19 and X13 with slip detection, the increment of the ball that did not slip"},
}};
static_assert(RowsAreIndexed(kFusionModes), "kFusionModes: one row per FusionMode");

struct EstimatorParams {
  double k_scale = 1.0;
  double phi_offset_deg = 0.0;
  int median_window = 1;
  // a scenario file without these keys takes the sensor's (src/scenario/hardware_mirror.h)
  double ball_diameter_m = 0.019;
  int counts_per_rev = 425;
  int median_spike_counts = 0;
  bool ik_use_tilt = true;
  std::string tilt_source = "ee_imu";
  bool tilt_compensation = false;
  std::string attitude_pairing = "held";
  std::string fusion = "none";
  // second ball (X13), used with fusion = dual_ball; unset: sensors.trackball.second_*
  double second_ball_diameter_m = 0.013;
  int second_counts_per_rev = 300;
  int second_sign_x = 1;
  int second_sign_z = 1;
  double slip_margin_counts = 3.0;
  double slip_ratio = 0.02;
  double slip_noise_m_per_sqrtm = 0.003;
  TactileInertialParams inertial;
  EeGeometry geometry;

  template <typename A>
  void Serialize(A* a) {
    a->Visit("k_scale", &k_scale,
             "trackball constant scale, k = k_scale * pi * D / N (the paper calibrated 1.04)");
    a->Visit("phi_offset_deg", &phi_offset_deg,
             "EE-IMU heading offset correction added to phi_IMU (the paper calibrated 1) [deg]");
    a->Visit("median_window", &median_window,
             "median filter window on the increments (1 = off, 3 = the paper's 3-sample median)");
    a->Visit("ball_diameter_m", &ball_diameter_m,
             "trackball diameter D assumed onboard [m] (unset: sensors.trackball.ball_diameter_m)");
    a->Visit("counts_per_rev", &counts_per_rev,
             "trackball counts per revolution N onboard (unset: sensors.trackball.counts_per_rev)");
    a->Visit("median_spike_counts", &median_spike_counts,
             "median_window > 1: keep an increment within this many counts of its window's median "
             "as measured (a spike gate that does not bias count quantisation; the pure median "
             "of 20 Hz increments misreads a smooth path by up to ~1 %); 0 = the pure median "
             "(paper)");
    a->Visit("ik_use_tilt", &ik_use_tilt,
             "eq 5 rotates the arm by the full R_SB of eq 1, IMU pitch and roll included (true, "
             "paper), or by the yaw Rz(-theta) only, arm level in S (false)");
    static const std::string kTiltSourceDoc =
        "attitude source of phi and theta_IMU in eq 1: " + JoinNamesWithDocs(kTiltSources);
    static const std::string kAttitudePairingDoc =
        "EE attitude paired with a trackball increment in eqs 3-4: " +
        JoinNamesWithDocs(kAttitudePairings);
    static const std::string kFusionDoc = "odometry source: " + JoinNamesWithDocs(kFusionModes);
    a->Visit("tilt_source", &tilt_source, kTiltSourceDoc.c_str());
    a->Visit("tilt_compensation", &tilt_compensation,
             "eqs 3-4 with the plate's tilt: solve the ball's rolling axis in the wall plane from "
             "the EE IMU roll and pitch (true; pushing pitches the plate a few degrees) or take "
             "the sensor axes as the wall's, p_SO += Ry(phi) k m (false, paper)");
    a->Visit("attitude_pairing", &attitude_pairing, kAttitudePairingDoc.c_str());
    a->Visit("fusion", &fusion, kFusionDoc.c_str());
    a->Visit("second_ball_diameter_m", &second_ball_diameter_m,
             "X13 diameter assumed onboard [m] (unset: sensors.trackball.second_ball_diameter_m)");
    a->Visit("second_counts_per_rev", &second_counts_per_rev,
             "X13 counts per revolution onboard (unset: sensors.trackball.second_counts_per_rev)");
    a->Visit("second_sign_x", &second_sign_x, "X13 count axis sign against x_O (mounting): 1 | -1");
    a->Visit("second_sign_z", &second_sign_z, "X13 count axis sign against z_O: 1 | -1");
    a->Visit("slip_margin_counts", &slip_margin_counts,
             "dual_ball slip detector: absolute tolerance [counts of the coarser ball]");
    a->Visit("slip_ratio", &slip_ratio,
             "dual_ball slip detector: relative tolerance (share of the longer travel, 0..1)");
    a->Visit("slip_noise_m_per_sqrtm", &slip_noise_m_per_sqrtm,
             "dual_ball slip detector: travel-noise tolerance, times sqrt(2 x travel); 0.003 = 1.5 "
             "sigma of the paper sets' noise (2 sigma missed 0.75-0.9 mm slides) [m/sqrt(m)]");
    a->Visit("inertial", &inertial,
             "tactile-inertial state estimator of mission.feedback: tactile");
  }
};

}  // namespace tacsim::estimator
