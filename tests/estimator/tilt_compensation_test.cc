// estimator.tilt_compensation: the plate pitched by theta_IMU sees only cos(theta) of
// the rolling about the wall's vertical; the compensation solves the rolling in the wall plane.

#include <gtest/gtest.h>

#include <cmath>

#include "core/rotation.h"
#include "odometry_rig.h"

namespace tacsim::estimator {
namespace {

using odometry_test::kDeg;
using odometry_test::kK0;
using odometry_test::OdometryRig;

// counts the sensor reads for a wall travel (dx_S, dz_S) with the plate at Ry(heading) Rx(pitch)
// in S: the ball's rotation w = (dz, 0, -dx) / r in S, read as (-w_P.z, w_P.x) r in the plate
Eigen::Vector2d PlateTravel(double dx_S, double dz_S, double heading_rad, double pitch_rad) {
  const Eigen::Matrix3d R_PS = (Ry(heading_rad) * Rx(pitch_rad)).transpose();
  const Eigen::Vector3d w_P = R_PS * Eigen::Vector3d(dz_S, 0.0, -dx_S);
  return {-w_P.z(), w_P.x()};
}

EstimatorParams Compensated() {
  EstimatorParams p;
  p.tilt_compensation = true;
  return p;
}

TEST(TiltCompensationTest, PitchedPlateReadsCosineShortAndIsRecovered) {
  // 0.1 m along x_S with the plate pitched 5 deg: the sensor reads 0.1 cos 5 deg = 99.62 mm
  const double pitch = 5.0 * kDeg;
  const Eigen::Vector2d read = PlateTravel(0.1, 0.0, 0.0, pitch);
  EXPECT_NEAR(read.x(), 0.1 * std::cos(pitch), 1e-15) << "plate x travel, by hand";
  EXPECT_NEAR(read.y(), 0.0, 1e-15) << "plate z travel";
  const int64_t counts = std::llround(read.x() / kK0);  // 709 counts
  for (const bool compensate : {false, true}) {
    OdometryRig rig(compensate ? Compensated() : EstimatorParams{});
    rig.Attitude(0, 0.0, pitch);
    rig.Joints(0, 0.0, 0.0);
    rig.Ball(0, 0, 0);
    rig.odometry.StartContact(0);
    rig.Ball(50000, counts, 0);
    const double expected = compensate ? 0.1 : 0.1 * std::cos(pitch);
    EXPECT_NEAR(rig.out.p_SO.x(), expected, kK0) << "p_SO.x, compensation " << compensate;
    EXPECT_NEAR(rig.out.p_SO.z(), 0.0, 1e-12) << "p_SO.z, compensation " << compensate;
  }
}

TEST(TiltCompensationTest, HeadingAndPitchTogether) {
  // 60 mm along x_S and 80 mm up with heading 10 deg and pitch 4 deg
  const double heading = 10.0 * kDeg, pitch = 4.0 * kDeg;
  const Eigen::Vector2d read = PlateTravel(0.06, 0.08, heading, pitch);
  OdometryRig rig(Compensated());
  rig.Attitude(0, heading, pitch);
  rig.Joints(0, 0.0, 0.0);
  rig.Ball(0, 0, 0);
  rig.odometry.StartContact(0);
  rig.Ball(50000, std::llround(read.x() / kK0), std::llround(read.y() / kK0));
  EXPECT_NEAR(rig.out.p_SO.x(), 0.06, 1.5 * kK0) << "p_SO.x";
  EXPECT_NEAR(rig.out.p_SO.z(), 0.08, 1.5 * kK0) << "p_SO.z";
}

TEST(TiltCompensationTest, LevelPlateIsEquationFour) {
  // pitch 0: the projection is Ry(heading), eq 4 (to rounding)
  OdometryRig paper, compensated(Compensated());
  for (OdometryRig* rig : {&paper, &compensated}) {
    rig->Attitude(0, 20.0 * kDeg, 0.0);
    rig->Joints(0, 0.0, 0.0);
    rig->Ball(0, 0, 0);
    rig->odometry.StartContact(0);
    rig->Ball(50000, 300, -120);
  }
  EXPECT_NEAR(compensated.out.p_SO.x(), paper.out.p_SO.x(), 1e-15) << "p_SO.x";
  EXPECT_NEAR(compensated.out.p_SO.z(), paper.out.p_SO.z(), 1e-15) << "p_SO.z";
}

}  // namespace
}  // namespace tacsim::estimator
