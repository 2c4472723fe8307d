// estimator.attitude_pairing: which EE attitude eqs 3-4 pair with a trackball
// increment. held (paper) = the latest sample; window_mean = the mean of the samples received
// since the previous trackball sample. Hand-computed cases.

#include <gtest/gtest.h>

#include <cmath>
#include <stdexcept>
#include <string>

#include "odometry_rig.h"

namespace tacsim::estimator {
namespace {

using odometry_test::kDeg;
using odometry_test::kK0;
using odometry_test::OdometryRig;

EstimatorParams Pairing(const char* pairing, bool tilt_compensation = false) {
  EstimatorParams p;
  p.attitude_pairing = pairing;
  p.tilt_compensation = tilt_compensation;
  return p;
}

TEST(AttitudePairingTest, WindowMeanPairsTheIncrementWithTheMeanHeading) {
  // phi 1..5 deg at 10..50 ms, 712 counts along x_O: held turns them by 5 deg, the window
  // mean by 3 deg: p_SO = k m (cos phi, 0, -sin phi)
  for (const char* pairing : {"held", "window_mean"}) {
    OdometryRig rig(Pairing(pairing));
    rig.StartAtOrigin(0.0);
    for (int i = 1; i <= 5; ++i) rig.Attitude(10000 * i, i * kDeg);
    rig.Ball(50000, 712, 0);
    const double phi = std::string(pairing) == "held" ? 5.0 * kDeg : 3.0 * kDeg;
    EXPECT_NEAR(rig.out.p_SO.x(), 712 * kK0 * std::cos(phi), 1e-15) << pairing << ": p_SO.x";
    EXPECT_NEAR(rig.out.p_SO.z(), -712 * kK0 * std::sin(phi), 1e-15) << pairing << ": p_SO.z";
    // eq 1 keeps the held attitude either way
    EXPECT_DOUBLE_EQ(rig.out.tilt_phi_rad, 5.0 * kDeg) << pairing << ": phi of eq 1";
  }
}

TEST(AttitudePairingTest, WindowMeanAveragesThePitchOfTheTiltCompensation) {
  // heading 0, pitch 2, 4, 6 deg: the compensated travel is m k / cos(pitch), pitch the mean 4 deg
  OdometryRig rig(Pairing("window_mean", true));
  rig.StartAtOrigin(0.0);
  for (int i = 1; i <= 3; ++i) rig.Attitude(15000 * i, 0.0, 2.0 * i * kDeg);
  rig.Ball(50000, 709, 0);
  EXPECT_NEAR(rig.out.p_SO.x(), 709 * kK0 / std::cos(4.0 * kDeg), 1e-15) << "p_SO.x";
  EXPECT_NEAR(rig.out.p_SO.z(), 0.0, 1e-15) << "p_SO.z";
}

TEST(AttitudePairingTest, EachWindowStartsAfterThePreviousTrackballSample) {
  // window 1: phi 10 deg; window 2: 20 and 30 deg (mean 25): 100 counts each along x_O
  OdometryRig rig(Pairing("window_mean"));
  rig.StartAtOrigin(0.0);
  rig.Attitude(25000, 10.0 * kDeg);
  rig.Ball(50000, 100, 0);
  rig.Attitude(60000, 20.0 * kDeg);
  rig.Attitude(90000, 30.0 * kDeg);
  rig.Ball(100000, 200, 0);
  const double x = 100 * kK0 * (std::cos(10.0 * kDeg) + std::cos(25.0 * kDeg));
  const double z = -100 * kK0 * (std::sin(10.0 * kDeg) + std::sin(25.0 * kDeg));
  EXPECT_NEAR(rig.out.p_SO.x(), x, 1e-15) << "p_SO.x after two windows";
  EXPECT_NEAR(rig.out.p_SO.z(), z, 1e-15) << "p_SO.z after two windows";
}

TEST(AttitudePairingTest, AWindowWithoutAttitudeKeepsTheHeldOne) {
  // no EE attitude after the one at t = 0 (40 deg): the increment turns by the held 40 deg
  OdometryRig rig(Pairing("window_mean"));
  rig.StartAtOrigin(40.0 * kDeg);
  rig.Ball(50000, 300, 0);
  EXPECT_NEAR(rig.out.p_SO.z(), -300 * kK0 * std::sin(40.0 * kDeg), 1e-15)
      << "p_SO.z, no attitude in the window";
}

TEST(AttitudePairingTest, HeadingsAcrossPlusMinus180DegreesAverageTo180) {
  // +179 and -179 deg are 2 deg apart: their mean is 180 deg (a plain mean would be 0 deg and
  // read the travel forward instead of backward)
  OdometryRig rig(Pairing("window_mean"));
  rig.StartAtOrigin(0.0);
  rig.Attitude(20000, 179.0 * kDeg);
  rig.Attitude(40000, -179.0 * kDeg);
  rig.Ball(50000, 500, 0);
  EXPECT_NEAR(rig.out.p_SO.x(), -500 * kK0, 1e-12) << "p_SO.x at a 180 deg heading";
  EXPECT_NEAR(rig.out.p_SO.z(), 0.0, 1e-12) << "p_SO.z at a 180 deg heading";
}

TEST(AttitudePairingTest, PhiOffsetIsAddedToTheMean) {
  // phi 0 and 2 deg (mean 1) plus phi_offset_deg 1: the increment turns by 2 deg
  EstimatorParams p = Pairing("window_mean");
  p.phi_offset_deg = 1.0;
  OdometryRig rig(p);
  rig.StartAtOrigin(0.0);
  rig.Attitude(20000, 0.0);
  rig.Attitude(40000, 2.0 * kDeg);
  rig.Ball(50000, 400, 0);
  EXPECT_NEAR(rig.out.p_SO.z(), -400 * kK0 * std::sin(2.0 * kDeg), 1e-15) << "p_SO.z";
}

TEST(AttitudePairingTest, UnknownPairingIsRejectedWithItsKey) {
  EstimatorParams p = Pairing("midpoint");
  EXPECT_EQ(TactileOdometry::ValidateParams(p),
            "attitude_pairing: unknown value 'midpoint'; valid values: held, window_mean")
      << "ValidateParams message";
  EXPECT_THROW(TactileOdometry{p}, std::invalid_argument) << "construction with 'midpoint'";
}

}  // namespace
}  // namespace tacsim::estimator
