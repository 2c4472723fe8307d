// The resets the odometry's contact transitions rely on: StartContact after a loss restarts the
// median filters, the heading history and the segment's baseline time, so the increments after
// a regain are those of an odometry started there; Reset leaves nothing of a previous flight;
// TactileInertialFilter::Start from a used filter is a fresh filter's Start.

#include <gtest/gtest.h>

#include <cmath>
#include <string>

#include "estimator/tactile_inertial_filter.h"
#include "odometry_rig.h"

namespace tacsim::estimator {
namespace {

using odometry_test::kDeg;
using odometry_test::OdometryRig;

// Every field of two odometry outputs, bit for bit.
void ExpectSameOutput(const EstimatorOutput& a, const EstimatorOutput& b, const std::string& at) {
  SCOPED_TRACE(at);
  EXPECT_EQ(a.t_us, b.t_us) << "t_us";
  EXPECT_EQ(a.valid, b.valid) << "valid";
  EXPECT_EQ(a.phase, b.phase) << "phase";
  EXPECT_EQ(a.t_contact_us, b.t_contact_us) << "t_contact_us";
  EXPECT_EQ(a.p_SO, b.p_SO) << "p_SO";
  EXPECT_EQ(a.R_SB, b.R_SB) << "R_SB";
  EXPECT_EQ(a.yaw_SB_rad, b.yaw_SB_rad) << "yaw_SB_rad";
  EXPECT_EQ(a.p_SB, b.p_SB) << "p_SB";
  EXPECT_EQ(a.heading_rad, b.heading_rad) << "heading_rad";
  EXPECT_EQ(a.tilt_phi_rad, b.tilt_phi_rad) << "tilt_phi_rad";
  EXPECT_EQ(a.tilt_theta_rad, b.tilt_theta_rad) << "tilt_theta_rad";
  EXPECT_EQ(a.d_m, b.d_m) << "d_m";
  EXPECT_EQ(a.theta_rad, b.theta_rad) << "theta_rad";
  EXPECT_EQ(a.m_raw_x, b.m_raw_x) << "m_raw_x";
  EXPECT_EQ(a.m_raw_z, b.m_raw_z) << "m_raw_z";
  EXPECT_EQ(a.m_x, b.m_x) << "m_x";
  EXPECT_EQ(a.m_z, b.m_z) << "m_z";
  EXPECT_EQ(a.dp_SO, b.dp_SO) << "dp_SO";
  EXPECT_EQ(a.path_length_m, b.path_length_m) << "path_length_m";
  EXPECT_EQ(a.slip, b.slip) << "slip";
  EXPECT_EQ(a.m_raw_x13_x, b.m_raw_x13_x) << "m_raw_x13_x";
  EXPECT_EQ(a.m_raw_x13_z, b.m_raw_x13_z) << "m_raw_x13_z";
  EXPECT_EQ(a.slip_tolerance_m, b.slip_tolerance_m) << "slip_tolerance_m";
  EXPECT_EQ(a.counts.trackball_samples_integrated, b.counts.trackball_samples_integrated)
      << "trackball_samples_integrated";
  EXPECT_EQ(a.counts.trackball_samples_dropped, b.counts.trackball_samples_dropped)
      << "trackball_samples_dropped";
  EXPECT_EQ(a.counts.joint_samples, b.counts.joint_samples) << "joint_samples";
  EXPECT_EQ(a.counts.ee_attitude_samples, b.counts.ee_attitude_samples) << "ee_attitude_samples";
  EXPECT_EQ(a.counts.body_attitude_samples, b.counts.body_attitude_samples)
      << "body_attitude_samples";
  EXPECT_EQ(a.counts.contact_losses, b.counts.contact_losses) << "contact_losses";
  EXPECT_EQ(a.joint_age_us, b.joint_age_us) << "joint_age_us";
  EXPECT_EQ(a.attitude_age_us, b.attitude_age_us) << "attitude_age_us";
}

// A flight segment in contact from t0: the heading turns, the ball rolls unevenly (a spike
// every 7th sample for the median), attitudes arrive at 4x the trackball rate.
void Roll(OdometryRig* rig, int64_t t0_us, int samples, int64_t* x, int64_t* z, double phi0_rad) {
  for (int i = 1; i <= samples; ++i) {
    const int64_t t = t0_us + 50000 * i;
    for (int k = 1; k <= 4; ++k) {
      rig->Attitude(t - 50000 + 12500 * k, phi0_rad + 0.002 * (4 * i + k), 0.01 * std::sin(i));
    }
    rig->Joints(t - 10000, -0.003 + 0.0001 * (i % 5), 0.02 * std::cos(0.3 * i));
    *x += 80 + (i % 7 == 0 ? 600 : 3 * (i % 4));
    *z += -20 + 5 * (i % 3);
    rig->Ball(t, *x, *z);
  }
}

EstimatorParams MedianParams() {
  EstimatorParams params;
  params.median_window = 5;
  params.attitude_pairing = "window_mean";
  return params;
}

TEST(OdometryResetTest, StartContactAfterALossIsAFreshStartOfTheSegment) {
  const EstimatorParams params = MedianParams();
  OdometryRig lost(params);
  lost.StartAtOrigin(0.0);
  int64_t x = 0, z = 0;
  Roll(&lost, 0, 30, &x, &z, 0.0);
  const int64_t t_stop = 30 * 50000 + 1000;
  lost.odometry.StopContact(t_stop);
  // in the air: the ball spins, the plate turns by 30 deg
  int64_t t = 30 * 50000;
  for (int i = 1; i <= 10; ++i) {
    t += 50000;
    lost.Attitude(t - 1000, 30.0 * kDeg);
    x += 400;
    lost.Ball(t, x, z);
  }
  ASSERT_FALSE(lost.out.valid) << "valid during the loss";
  // regain: StartContact(t_r) comes before the sample stamped t_r is read, and the ball spun
  // on between the last sample of the loss and t_r
  const int64_t t_r = t + 50000;
  lost.Attitude(t_r - 1000, 30.0 * kDeg);
  lost.Joints(t_r - 1000, -0.003, 0.0);
  lost.odometry.StartContact(t_r);
  x += 300;
  lost.Ball(t_r, x, z);
  EXPECT_EQ(lost.out.dp_SO, Eigen::Vector3d::Zero())
      << "dp_SO [m] of the sample stamped at the regain (only the baseline)";
  EXPECT_EQ(lost.out.m_x, 0) << "m_x [counts] of the sample stamped at the regain";

  // a fresh odometry started at t_r with the same held inputs and baseline
  OdometryRig fresh(params);
  fresh.Attitude(t_r - 1000, 30.0 * kDeg);
  fresh.Joints(t_r - 1000, -0.003, 0.0);
  fresh.Ball(t_r, x, z);
  fresh.odometry.StartContact(t_r);
  int64_t x_fresh = x, z_fresh = z;
  for (int i = 1; i <= 20; ++i) {
    Roll(&lost, t_r + 50000 * (i - 1), 1, &x, &z, 30.0 * kDeg + 0.01 * i);
    Roll(&fresh, t_r + 50000 * (i - 1), 1, &x_fresh, &z_fresh, 30.0 * kDeg + 0.01 * i);
    const std::string at = "sample " + std::to_string(i) + " after the regain";
    EXPECT_EQ(lost.out.dp_SO, fresh.out.dp_SO) << "dp_SO [m] (median and heading history), " << at;
    EXPECT_EQ(lost.out.m_x, fresh.out.m_x) << "m_x [counts] after the median, " << at;
    EXPECT_EQ(lost.out.m_z, fresh.out.m_z) << "m_z [counts] after the median, " << at;
    EXPECT_EQ(lost.out.heading_rad, fresh.out.heading_rad) << "paired heading [rad], " << at;
    EXPECT_TRUE(lost.out.valid) << "valid, " << at;
  }
}

TEST(OdometryResetTest, ResetThenReplayMatchesAFreshOdometry) {
  EstimatorParams params = MedianParams();
  params.fusion = "dual_ball";
  params.median_spike_counts = 50;
  const auto fly = [](OdometryRig* rig, bool lose) {
    int64_t x = 0, z = 0, x13 = 0, z13 = 0;
    rig->StartAtOrigin(0.1);
    for (int i = 1; i <= 60; ++i) {
      const int64_t t = 50000 * i;
      rig->Attitude(t - 20000, 0.1 + 0.003 * i, 0.02);
      rig->BodyAttitude(t - 20000, 0.01, 0.02);
      rig->Joints(t - 10000, -0.003, 0.01 * std::sin(0.2 * i));
      x += 90 + (i % 9 == 0 ? 400 : 0);
      z += 10;
      x13 += i % 5 == 0 ? 10 : 120;  // the X13 slips every 5th sample
      z13 += 14;
      if (lose && i == 30) rig->odometry.StopContact(t - 5000);
      if (lose && i == 40) rig->odometry.StartContact(t - 5000);
      TrackballSample b19, b13;
      b19.t_us = b13.t_us = t;
      b19.counts_x = x;
      b19.counts_z = z;
      b13.counts_x = x13;
      b13.counts_z = z13;
      rig->odometry.OnTrackballs(b19, b13, &rig->out);
    }
  };
  OdometryRig used(params);
  fly(&used, true);
  ASSERT_EQ(used.out.counts.contact_losses, 1) << "contact losses of the first flight";
  used.odometry.Reset();
  OdometryRig fresh(params);
  ExpectSameOutput(used.odometry.output(), fresh.odometry.output(), "right after Reset");
  EXPECT_EQ(used.odometry.phase(), fresh.odometry.phase()) << "phase after Reset";
  EXPECT_EQ(used.odometry.t_contact_us(), fresh.odometry.t_contact_us()) << "t_c after Reset";
  // the second flight without a loss ends as a fresh odometry's
  fly(&used, false);
  fly(&fresh, false);
  ExpectSameOutput(used.out, fresh.out, "end of the second flight");
}

TEST(OdometryResetTest, ResetReplayEveryOutputMatches) {
  const EstimatorParams params = MedianParams();
  OdometryRig used(params);
  used.StartAtOrigin(0.0);
  int64_t x = 0, z = 0;
  Roll(&used, 0, 25, &x, &z, 0.2);
  used.odometry.StopContact(25 * 50000 - 1);
  used.odometry.Reset();
  OdometryRig fresh(params);
  used.StartAtOrigin(0.0);
  fresh.StartAtOrigin(0.0);
  int64_t xu = 0, zu = 0, xf = 0, zf = 0;
  for (int i = 0; i < 25; ++i) {
    Roll(&used, 50000 * i, 1, &xu, &zu, -0.4 + 0.02 * i);
    Roll(&fresh, 50000 * i, 1, &xf, &zf, -0.4 + 0.02 * i);
    ExpectSameOutput(used.out, fresh.out, "sample " + std::to_string(i) + " after Reset");
    if (::testing::Test::HasFailure()) break;
  }
}

TEST(InertialFilterResetTest, StartOfAUsedFilterEqualsAFreshFiltersStart) {
  const TactileInertialParams params;
  WallFrameInW wall;
  wall.yaw_WS_rad = 0.3;
  wall.p_WO_c = Eigen::Vector3d(1.0, 2.0, 1.5);
  InitialBodyState body;
  body.t_us = 1000000;
  body.p_WB = Eigen::Vector3d(1.0, 2.3, 1.5);
  body.q_WB = Eigen::Quaterniond(Eigen::AngleAxisd(0.3, Eigen::Vector3d::UnitZ()));
  AttitudeSample attitude;
  attitude.t_us = body.t_us;
  attitude.q_WI = body.q_WB;

  TactileInertialFilter used(params, EeGeometry{});
  used.Start(wall, body, attitude);
  for (int i = 1; i <= 600; ++i) {
    ImuSample imu;
    imu.t_us = body.t_us + 2000 * i;
    imu.accel_mps2 = Eigen::Vector3d(0.2, -0.1, 9.9);
    imu.gyro_radps = Eigen::Vector3d(0.01, 0.02, 0.03);
    AttitudeSample a = attitude;
    a.t_us = imu.t_us;
    used.OnImu(imu, a);
    if (i % 20 == 0) used.OnWallFix(imu.t_us - 30000, Eigen::Vector3d(0.01 * i, 0.3, 0.0));
  }
  used.RebaseWallFixes();
  ASSERT_GT(used.estimate().wall_fixes, 0) << "wall fixes of the first run";

  // a second start, later, at another wall
  WallFrameInW wall2;
  wall2.yaw_WS_rad = -0.5;
  InitialBodyState body2 = body;
  body2.t_us = 5000000;
  body2.p_WB = Eigen::Vector3d(0.0, 0.3, 1.2);
  AttitudeSample attitude2 = attitude;
  attitude2.t_us = body2.t_us;
  used.Start(wall2, body2, attitude2);
  TactileInertialFilter fresh(params, EeGeometry{});
  fresh.Start(wall2, body2, attitude2);
  for (int i = 0; i <= 200; ++i) {
    if (i > 0) {
      ImuSample imu;
      imu.t_us = body2.t_us + 2000 * i;
      imu.accel_mps2 = Eigen::Vector3d(-0.1, 0.05, 9.8);
      AttitudeSample a = attitude2;
      a.t_us = imu.t_us;
      used.OnImu(imu, a);
      fresh.OnImu(imu, a);
      if (i % 25 == 0) {
        const Eigen::Vector3d fix(0.002 * i, 0.3, 0.001 * i);
        used.OnWallFix(imu.t_us - 20000, fix);
        fresh.OnWallFix(imu.t_us - 20000, fix);
      }
    }
    const InertialEstimate& u = used.estimate();
    const InertialEstimate& f = fresh.estimate();
    const std::string at = "IMU sample " + std::to_string(i) + " after the second Start";
    EXPECT_EQ(u.p_SB, f.p_SB) << "p_SB [m], " << at;
    EXPECT_EQ(u.v_SB_S, f.v_SB_S) << "v_SB_S [m/s], " << at;
    EXPECT_EQ(u.accel_bias_S, f.accel_bias_S) << "accel_bias_S [m/s^2], " << at;
    EXPECT_EQ(u.p_WB, f.p_WB) << "p_WB [m], " << at;
    EXPECT_EQ(u.w_WB_B, f.w_WB_B) << "w_WB_B [rad/s], " << at;
    EXPECT_EQ(u.psi_offset_rad, f.psi_offset_rad) << "psi_offset_rad, " << at;
    EXPECT_EQ(u.wall_fixes, f.wall_fixes) << "wall fixes, " << at;
    EXPECT_EQ(u.wall_rebases, f.wall_rebases) << "wall rebases, " << at;
    EXPECT_EQ(u.wall_fix_offset_xz, f.wall_fix_offset_xz) << "wall fix offset [m], " << at;
    EXPECT_EQ(u.t_last_fix_us, f.t_last_fix_us) << "time of the last fix, " << at;
    if (::testing::Test::HasFailure()) break;
  }
}

}  // namespace
}  // namespace tacsim::estimator
