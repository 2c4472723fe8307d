#include "control/yaw_aligner.h"

#include <gtest/gtest.h>

#include <cmath>

#include "core/rotation.h"

namespace tacsim::control {
namespace {

YawAlignerParams Params() {
  YawAlignerParams p;
  p.band_rad = 2.0 * kDegToRad;
  p.rate_radps = 1.0 * kDegToRad;
  p.period_s = 0.05;
  return p;
}

// theta (paper sign) of an EE lying flat on a wall: R_BE = R_WB^T R_WS, theta = its yaw
double ThetaOnWall(const Eigen::Matrix3d& R_WB, const Eigen::Matrix3d& R_WS) {
  const Eigen::Matrix3d R_BE = R_WB.transpose() * R_WS;
  return std::atan2(R_BE(1, 0), R_BE(0, 0));
}

TEST(YawAlignerTest, WallTurnedCounterClockwiseGivesPositiveThetaAndTurnsTheBodyCounterClockwise) {
  // body at yaw 180 deg faces a wall at world +y; the wall turned CCW by 15 deg: R_WS = Rz(195)
  const Eigen::Matrix3d R_WB = Rz(kPi);
  const Eigen::Matrix3d R_WS = Rz(kPi + 15.0 * kDegToRad);
  const double theta = ThetaOnWall(R_WB, R_WS);
  EXPECT_NEAR(theta, 15.0 * kDegToRad, 1e-12) << "theta of the passive joint on the turned wall";

  YawAligner aligner(Params());
  aligner.Reset(kPi);
  aligner.Step(theta);
  EXPECT_GT(aligner.gamma_des_rad(), kPi) << "gamma_des must increase (CCW) for theta > 0";
  EXPECT_NEAR(aligner.last_increment_rad(), 0.05 * kDegToRad, 1e-15) << "increment 0.05 deg";
  // after the body turned, the joint angle shrank: the loop closes toward theta = 0
  EXPECT_LT(ThetaOnWall(Rz(aligner.gamma_des_rad()), R_WS), theta) << "theta after one step";
}

TEST(YawAlignerTest, ClosedLoopStopsInsideTheDeadBandAfterTheHandCountedTicks) {
  // wall at 195.02 deg, body starts at 180 deg: theta0 = 15.02 deg, 0.05 deg per tick while
  // |theta| >= 2 deg: steps while 15.02 - 0.05 (i - 1) >= 2, i.e. i <= 261; theta_end = 1.97 deg
  const Eigen::Matrix3d R_WS = Rz(kPi + 15.02 * kDegToRad);
  YawAligner aligner(Params());
  aligner.Reset(kPi);
  int steps = 0;
  for (int i = 0; i < 1000; ++i) {
    const double theta = ThetaOnWall(Rz(aligner.gamma_des_rad()), R_WS);
    aligner.Step(theta);
    if (aligner.last_increment_rad() != 0.0) ++steps;
  }
  EXPECT_EQ(steps, 261) << "ticks with a yaw increment";
  EXPECT_NEAR(aligner.gamma_des_rad(), kPi + 13.05 * kDegToRad, 1e-9) << "final gamma_des";
  EXPECT_NEAR(ThetaOnWall(Rz(aligner.gamma_des_rad()), R_WS), 1.97 * kDegToRad, 1e-9)
      << "final theta inside the 2 deg band";
}

TEST(YawAlignerTest, RateIsOneDegreePerSecondTwentyTicksPerDegree) {
  YawAligner aligner(Params());
  aligner.Reset(1.0);
  for (int i = 0; i < 20; ++i) aligner.Step(10.0 * kDegToRad);
  EXPECT_NEAR(aligner.gamma_des_rad() - 1.0, 1.0 * kDegToRad, 1e-14)
      << "20 ticks at 20 Hz, 1 deg/s: +1 deg";
  for (int i = 0; i < 40; ++i) aligner.Step(-3.0 * kDegToRad);
  EXPECT_NEAR(aligner.gamma_des_rad() - 1.0, -1.0 * kDegToRad, 1e-14)
      << "40 ticks with negative theta: -2 deg";
}

TEST(YawAlignerTest, DeadBandOfTwoDegrees) {
  const YawAligner aligner(Params());
  EXPECT_EQ(aligner.Increment(1.99 * kDegToRad), 0.0) << "inside the band (+1.99 deg)";
  EXPECT_EQ(aligner.Increment(-1.99 * kDegToRad), 0.0) << "inside the band (-1.99 deg)";
  EXPECT_EQ(aligner.Increment(0.0), 0.0) << "theta = 0";
  // eq 12: the band is |theta| < band, so 2 deg itself steps
  EXPECT_NEAR(aligner.Increment(2.0 * kDegToRad), 0.05 * kDegToRad, 1e-15) << "at +2 deg";
  EXPECT_NEAR(aligner.Increment(-2.5 * kDegToRad), -0.05 * kDegToRad, 1e-15) << "at -2.5 deg";
  EXPECT_EQ(aligner.Increment(std::nan("")), 0.0) << "a NaN reading must not turn the vehicle";
}

}  // namespace
}  // namespace tacsim::control
