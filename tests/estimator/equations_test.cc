// The paper's eqs 1-7 one at a time, through the estimator, against values computed by hand.

#include <gtest/gtest.h>

#include <cmath>

#include "odometry_rig.h"

namespace tacsim::estimator {
namespace {

using odometry_test::kDeg;
using odometry_test::kK0;
using odometry_test::OdometryRig;

TEST(OdometryEquationsTest, TrackballConstantIsPiDOverN) {
  OdometryRig rig;
  EXPECT_NEAR(rig.odometry.k_m_per_count(), 1.4044767e-4, 1e-11) << "k0 = pi 0.019 / 425 [m]";
  EstimatorParams calibrated;
  calibrated.k_scale = 1.04;
  OdometryRig rig_cal(calibrated);
  EXPECT_NEAR(rig_cal.odometry.k_m_per_count(), 1.4606558e-4, 1e-11) << "k = 1.04 k0 [m]";
}

TEST(OdometryEquationsTest, Eq2to4NeutralHeadingMapsOAxesOntoSAxes) {
  OdometryRig rig;
  rig.StartAtOrigin(0.0);
  ASSERT_TRUE(rig.Ball(50000, 1000, 0)) << "valid after the first increment";
  EXPECT_NEAR(rig.out.p_SO.x(), 1000 * kK0, 1e-12) << "p_SO.x after +1000 x_O counts, phi = 0";
  EXPECT_NEAR(rig.out.p_SO.y(), 0.0, 1e-15) << "p_SO.y stays on the wall";
  EXPECT_NEAR(rig.out.p_SO.z(), 0.0, 1e-12) << "p_SO.z after +1000 x_O counts, phi = 0";
  rig.Ball(100000, 1000, -400);
  EXPECT_NEAR(rig.out.p_SO.x(), 1000 * kK0, 1e-12) << "p_SO.x after -400 z_O counts, phi = 0";
  EXPECT_NEAR(rig.out.p_SO.z(), -400 * kK0, 1e-12) << "p_SO.z after -400 z_O counts, phi = 0";
  EXPECT_EQ(rig.out.m_raw_z, -400) << "raw z_O increment of the second sample";
  EXPECT_EQ(rig.out.m_x, 0) << "x_O increment of the second sample";
}

TEST(OdometryEquationsTest, Eq4PlusNinetyDegreesTurnsXoIntoMinusZs) {
  // Ry(+90) = [[0,0,1],[0,1,0],[-1,0,0]]: (m_x, 0, 0) -> (0, 0, -m_x) and (0, 0, m_z) -> (m_z, 0,
  // 0)
  OdometryRig rig;
  rig.StartAtOrigin(90.0 * kDeg);
  rig.Ball(50000, 1000, 0);
  EXPECT_NEAR(rig.out.p_SO.x(), 0.0, 1e-12) << "p_SO.x after +1000 x_O counts at phi = +90 deg";
  EXPECT_NEAR(rig.out.p_SO.z(), -1000 * kK0, 1e-12)
      << "p_SO.z after +1000 x_O counts at phi = +90 deg (down the wall)";
  rig.Ball(100000, 1000, 500);
  EXPECT_NEAR(rig.out.p_SO.x(), 500 * kK0, 1e-12)
      << "p_SO.x after +500 z_O counts at phi = +90 deg";
  EXPECT_NEAR(rig.out.p_SO.z(), -1000 * kK0, 1e-12) << "p_SO.z unchanged by z_O at phi = +90 deg";
}

TEST(OdometryEquationsTest, Eq4ThirtyDegrees) {
  // Ry(30) (1, 0, 0) = (cos 30, 0, -sin 30) = (0.8660254, 0, -0.5)
  OdometryRig rig;
  rig.StartAtOrigin(30.0 * kDeg);
  rig.Ball(50000, 2000, 0);
  EXPECT_NEAR(rig.out.p_SO.x(), 2000 * kK0 * 0.8660254037844386, 1e-12)
      << "p_SO.x after +2000 x_O counts at phi = 30 deg";
  EXPECT_NEAR(rig.out.p_SO.z(), -2000 * kK0 * 0.5, 1e-12)
      << "p_SO.z after +2000 x_O counts at phi = 30 deg";
  EXPECT_NEAR(rig.out.heading_rad, 30.0 * kDeg, 1e-15) << "heading used in eq 4";
  EXPECT_NEAR(rig.out.dp_SO.norm(), 2000 * kK0, 1e-12) << "|dp_SO| of the sample";
  EXPECT_NEAR(rig.out.path_length_m, 2000 * kK0, 1e-12) << "odometry path length";
}

TEST(OdometryEquationsTest, Eq3UsesTheHeadingHeldAtEachSample) {
  OdometryRig rig;
  rig.StartAtOrigin(0.0);
  rig.Ball(50000, 1000, 0);  // heading 0: +x_S
  rig.Attitude(60000, -90.0 * kDeg);
  rig.Ball(100000, 2000, 0);  // heading -90: Ry(-90) e_x = (0, 0, +1): up the wall
  EXPECT_NEAR(rig.out.p_SO.x(), 1000 * kK0, 1e-12) << "p_SO.x after an L-shaped move";
  EXPECT_NEAR(rig.out.p_SO.z(), 1000 * kK0, 1e-12) << "p_SO.z after an L-shaped move";
  EXPECT_NEAR(rig.out.path_length_m, 2000 * kK0, 1e-12) << "path length of the L";
}

TEST(OdometryEquationsTest, Eq1ThetaPlusTenDegreesGivesYawMinusTen) {
  OdometryRig rig;
  rig.StartAtOrigin(0.0);
  rig.Joints(10000, 0.0, 10.0 * kDeg);
  rig.Ball(50000, 0, 0);
  EXPECT_NEAR(rig.out.yaw_SB_rad, -10.0 * kDeg, 1e-15) << "gamma_SB at theta = +10 deg";
  // R_SB = Rz(-10 deg): x_B expressed in S is (cos 10, -sin 10, 0)
  EXPECT_NEAR(rig.out.R_SB(0, 0), 0.984807753012208, 1e-12) << "R_SB(0,0) at theta = +10 deg";
  EXPECT_NEAR(rig.out.R_SB(1, 0), -0.17364817766693033, 1e-12) << "R_SB(1,0) at theta = +10 deg";
  EXPECT_NEAR(rig.out.R_SB(2, 2), 1.0, 1e-12) << "R_SB(2,2) at theta = +10 deg";
  EXPECT_NEAR(rig.out.theta_rad, 10.0 * kDeg, 1e-15) << "held theta";
}

TEST(OdometryEquationsTest, Eq1OrderIsYawThenRollThenPitch) {
  OdometryRig rig;
  rig.StartAtOrigin(0.0);
  rig.Joints(10000, 0.0, 10.0 * kDeg);
  rig.Attitude(10000, 5.0 * kDeg, 0.0);
  rig.Ball(50000, 0, 0);
  // z_B in S: Rz(-10) Ry(5) e_z = Rz(-10) (sin 5, 0, cos 5) = (cos10 sin5, -sin10 sin5, cos5)
  const double s5 = std::sin(5.0 * kDeg), c5 = std::cos(5.0 * kDeg);
  const double s10 = std::sin(10.0 * kDeg), c10 = std::cos(10.0 * kDeg);
  EXPECT_NEAR(rig.out.R_SB(0, 2), c10 * s5, 1e-12) << "R_SB(0,2), theta 10 deg, phi 5 deg";
  EXPECT_NEAR(rig.out.R_SB(1, 2), -s10 * s5, 1e-12) << "R_SB(1,2), theta 10 deg, phi 5 deg";
  EXPECT_NEAR(rig.out.R_SB(2, 2), c5, 1e-12) << "R_SB(2,2), theta 10 deg, phi 5 deg";

  // pitch alone: Rx(4) e_y = (0, cos 4, sin 4)
  rig.Joints(60000, 0.0, 0.0);
  rig.Attitude(60000, 0.0, 4.0 * kDeg);
  rig.Ball(100000, 0, 0);
  EXPECT_NEAR(rig.out.R_SB(1, 1), std::cos(4.0 * kDeg), 1e-12) << "R_SB(1,1) at theta_IMU = 4 deg";
  EXPECT_NEAR(rig.out.R_SB(2, 1), std::sin(4.0 * kDeg), 1e-12) << "R_SB(2,1) at theta_IMU = 4 deg";
}

TEST(OdometryEquationsTest, YawIsWrappedHalfOpen) {
  OdometryRig rig;
  rig.StartAtOrigin(0.0);
  rig.Joints(10000, 0.0, -180.0 * kDeg);
  rig.Ball(50000, 0, 0);
  EXPECT_NEAR(rig.out.yaw_SB_rad, -180.0 * kDeg, 1e-12) << "gamma_SB at theta = -180 deg";
}

TEST(OdometryEquationsTest, Eq5to7BodyPositionAtTenDegreesAndThreeMillimetres) {
  OdometryRig rig;
  rig.StartAtOrigin(0.0);
  rig.Joints(10000, -0.003, 10.0 * kDeg);
  rig.Ball(50000, 1000, 200);
  // p_SB = p_SO - Rz(-10)(0, -0.426, -0.067) - p_EO  (Rz(-theta) Rz(theta) p_EO = p_EO)
  //      = p_SO + (0.426 sin10 + 0.02044, 0.426 cos10 + 0.0423, 0.067 + 0.01688)
  EXPECT_NEAR(rig.out.p_SB.x(), 1000 * kK0 + 0.09441412368611232, 1e-12) << "p_SB.x";
  EXPECT_NEAR(rig.out.p_SB.y(), 0.46182810278320063, 1e-12) << "p_SB.y";
  EXPECT_NEAR(rig.out.p_SB.z(), 200 * kK0 + 0.08388, 1e-12) << "p_SB.z";
}

TEST(OdometryEquationsTest, Eq7CompressionBringsTheBodyCloserToTheWall) {
  OdometryRig rig;
  rig.StartAtOrigin(0.0);
  rig.Ball(50000, 0, 0);
  // d = 0: the body sits |p_BE0.y + p_EO.y| = 0.4713 m out of the wall
  EXPECT_NEAR(rig.out.p_SB.y(), 0.4713, 1e-12) << "p_SB.y at d = 0";
  EXPECT_NEAR(rig.out.p_SB.x(), 0.02044, 1e-12) << "p_SB.x at d = 0 (ball 2 cm right of B)";
  rig.Joints(60000, -0.003, 0.0);
  rig.Ball(100000, 0, 0);
  EXPECT_NEAR(rig.out.p_SB.y(), 0.4683, 1e-12) << "p_SB.y at d = -3 mm (3 mm closer)";
}

TEST(OdometryEquationsTest, Eq5WithAndWithoutTheImuTilt) {
  // theta = 0, d = 0, theta_IMU = 4 deg: p_BO = v = (-0.02044, -0.4713, -0.08388)
  // full eq 1: p_SB = -Rx(4) v = -(vx, c vy - s vz, s vy + c vz); yaw only: p_SB = -v
  const double c = std::cos(4.0 * kDeg), s = std::sin(4.0 * kDeg);
  const double vx = -0.02044, vy = -0.4713, vz = -0.08388;
  for (bool use_tilt : {true, false}) {
    EstimatorParams params;
    params.ik_use_tilt = use_tilt;
    OdometryRig rig(params);
    rig.StartAtOrigin(0.0);
    rig.Attitude(10000, 0.0, 4.0 * kDeg);
    rig.Ball(50000, 0, 0);
    const double y = use_tilt ? -(c * vy - s * vz) : -vy;
    const double z = use_tilt ? -(s * vy + c * vz) : -vz;
    EXPECT_NEAR(rig.out.p_SB.x(), -vx, 1e-12) << "p_SB.x, ik_use_tilt = " << use_tilt;
    EXPECT_NEAR(rig.out.p_SB.y(), y, 1e-12) << "p_SB.y, ik_use_tilt = " << use_tilt;
    EXPECT_NEAR(rig.out.p_SB.z(), z, 1e-12) << "p_SB.z, ik_use_tilt = " << use_tilt;
    // the published orientation is eq 1 either way
    EXPECT_NEAR(rig.out.R_SB(2, 1), s, 1e-12) << "R_SB(2,1), ik_use_tilt = " << use_tilt;
  }
}

TEST(OdometryEquationsTest, BodyImuTiltSourceLeavesTheHeadingOnTheEeImu) {
  EstimatorParams params;
  params.tilt_source = "body_imu";
  OdometryRig rig(params);
  rig.StartAtOrigin(90.0 * kDeg);  // EE IMU: heading +90 deg
  rig.Ball(25000, 0, 0);
  EXPECT_FALSE(rig.out.valid) << "valid without a body attitude when tilt_source = body_imu";
  rig.BodyAttitude(30000, 0.0, 4.0 * kDeg);
  rig.Ball(50000, 1000, 0);
  EXPECT_TRUE(rig.out.valid) << "valid once the body attitude arrived";
  // eq 4 still uses the EE heading (x_O -> -z_S); eq 1 uses the body's pitch, not the EE's roll
  EXPECT_NEAR(rig.out.p_SO.z(), -1000 * kK0, 1e-12) << "p_SO.z with the EE heading of 90 deg";
  EXPECT_NEAR(rig.out.R_SB(2, 1), std::sin(4.0 * kDeg), 1e-12) << "R_SB(2,1) from the body pitch";
  EXPECT_NEAR(rig.out.R_SB(0, 2), 0.0, 1e-12) << "R_SB(0,2) ignores the EE roll of 90 deg";
}

}  // namespace
}  // namespace tacsim::estimator
