// Contact handling: the baseline at t_c, ticks before t_c ignored, invalid estimates on contact
// loss, resumption, and the validity of the held inputs.

#include <gtest/gtest.h>

#include "odometry_rig.h"

namespace tacsim::estimator {
namespace {

using odometry_test::kK0;
using odometry_test::OdometryRig;

TEST(OdometryContactTest, TicksBeforeStartContactAreIgnored) {
  OdometryRig rig;
  rig.Attitude(0, 0.0);
  rig.Joints(0, 0.0, 0.0);
  // the ball rolls 5000 counts during the approach
  for (int i = 0; i <= 20; ++i) {
    EXPECT_FALSE(rig.Ball(50000 * i, 250 * i, -100 * i)) << "valid before contact, sample " << i;
    EXPECT_EQ(rig.out.phase, ContactPhase::kBeforeContact) << "phase before contact";
    EXPECT_EQ(rig.out.p_SO.norm(), 0.0) << "|p_SO| before contact";
  }
  rig.odometry.StartContact(1000000);  // t_c = the last sample's time: baseline (5000, -2000)
  EXPECT_EQ(rig.odometry.t_contact_us(), 1000000) << "latched t_c";
  EXPECT_TRUE(rig.Ball(1050000, 5300, -2000)) << "valid after t_c";
  EXPECT_NEAR(rig.out.p_SO.x(), 300 * kK0, 1e-12) << "p_SO.x = counts after t_c only";
  EXPECT_NEAR(rig.out.p_SO.z(), 0.0, 1e-12) << "p_SO.z = counts after t_c only";
  EXPECT_EQ(rig.out.t_contact_us, 1000000) << "t_c in the output";
  EXPECT_EQ(rig.out.counts.trackball_samples_integrated, 1) << "samples integrated";
  EXPECT_EQ(rig.out.counts.trackball_samples_dropped, 21) << "samples dropped before contact";
}

TEST(OdometryContactTest, SampleStampedAtTcArrivingLateIsTheBaseline) {
  OdometryRig rig;
  rig.Attitude(0, 0.0);
  rig.Joints(0, 0.0, 0.0);
  rig.Ball(0, 0, 0);
  rig.odometry.StartContact(50000);  // the controller decides before the 50 ms sample is read
  EXPECT_TRUE(rig.Ball(50000, 400, 0)) << "valid at t = t_c";
  EXPECT_EQ(rig.out.p_SO.norm(), 0.0) << "|p_SO| at t_c: the counts at t_c are the baseline";
  rig.Ball(100000, 1400, 0);
  EXPECT_NEAR(rig.out.p_SO.x(), 1000 * kK0, 1e-12) << "p_SO.x one sample after t_c";
}

TEST(OdometryContactTest, FirstSampleAfterTcIsTheBaselineWhenNoneCameBefore) {
  OdometryRig rig;
  rig.Attitude(0, 0.0);
  rig.Joints(0, 0.0, 0.0);
  rig.odometry.StartContact(0);
  // the driver has counted 9000 since its reset: none of it belongs to the contact
  rig.Ball(50000, 9000, 0);
  EXPECT_EQ(rig.out.p_SO.norm(), 0.0) << "|p_SO| after the first-ever sample";
  rig.Ball(100000, 9100, 0);
  EXPECT_NEAR(rig.out.p_SO.x(), 100 * kK0, 1e-12) << "p_SO.x after the second sample";
}

TEST(OdometryContactTest, ContactLossFlagsInvalidKeepsTheEstimateAndResumes) {
  OdometryRig rig;
  rig.StartAtOrigin(0.0);
  rig.Ball(50000, 1000, 0);
  ASSERT_TRUE(rig.out.valid) << "valid in contact";
  rig.odometry.StopContact(60000);
  EXPECT_EQ(rig.odometry.phase(), ContactPhase::kContactLost) << "phase after StopContact";
  // the ball spins freely in the air: 700 counts that must not count
  EXPECT_FALSE(rig.Ball(100000, 1700, 50)) << "valid during contact loss";
  EXPECT_EQ(rig.out.phase, ContactPhase::kContactLost) << "phase in the output during the loss";
  EXPECT_NEAR(rig.out.p_SO.x(), 1000 * kK0, 1e-12) << "p_SO.x kept during the loss";
  EXPECT_EQ(rig.out.counts.contact_losses, 1) << "contact losses";
  rig.Ball(150000, 1900, 50);
  rig.odometry.StartContact(150000);
  EXPECT_EQ(rig.odometry.t_contact_us(), 0) << "t_c stays the first contact";
  EXPECT_TRUE(rig.Ball(200000, 2200, 50)) << "valid after re-contact";
  EXPECT_NEAR(rig.out.p_SO.x(), 1300 * kK0, 1e-12) << "p_SO.x continues from the kept estimate";
  EXPECT_EQ(rig.out.counts.trackball_samples_integrated, 2) << "samples integrated across the loss";
}

TEST(OdometryContactTest, SampleStampedBeforeTheLossIsStillIntegrated) {
  OdometryRig rig;
  rig.StartAtOrigin(0.0);
  rig.odometry.StopContact(50000);  // called before the 50 ms sample is read
  EXPECT_TRUE(rig.Ball(50000, 800, 0)) << "valid for a sample stamped at the loss time";
  EXPECT_NEAR(rig.out.p_SO.x(), 800 * kK0, 1e-12) << "p_SO.x of the sample at the loss time";
  EXPECT_FALSE(rig.Ball(100000, 1800, 0)) << "valid after the loss";
  EXPECT_NEAR(rig.out.p_SO.x(), 800 * kK0, 1e-12) << "p_SO.x after the loss";
}

TEST(OdometryContactTest, MedianIsFlushedOnContactLoss) {
  EstimatorParams params;
  params.median_window = 3;
  OdometryRig rig(params);
  rig.StartAtOrigin(0.0);
  for (int i = 1; i <= 10; ++i) rig.Ball(50000 * i, 100 * i, 0);
  // one sample (100 counts) is still inside the median's delay
  EXPECT_NEAR(rig.out.p_SO.x(), 900 * kK0, 1e-12) << "p_SO.x with median 3 before the loss";
  rig.odometry.StopContact(500000);
  rig.Ball(550000, 1000, 0);
  EXPECT_NEAR(rig.out.p_SO.x(), 1000 * kK0, 1e-12) << "p_SO.x after the flush: all 1000 counts";
}

TEST(OdometryContactTest, RepeatedStartContactIsIgnored) {
  OdometryRig rig;
  rig.StartAtOrigin(0.0);
  rig.Ball(50000, 100, 0);
  rig.odometry.StartContact(120000);  // the controller re-announces the contact
  EXPECT_EQ(rig.odometry.t_contact_us(), 0) << "t_c after a repeated StartContact";
  rig.Ball(100000, 200, 0);
  EXPECT_NEAR(rig.out.p_SO.x(), 200 * kK0, 1e-12) << "p_SO.x after a repeated StartContact";
  EXPECT_TRUE(rig.out.valid) << "valid after a repeated StartContact";
}

TEST(OdometryContactTest, ValidNeedsAttitudeAndJoints) {
  OdometryRig rig;
  rig.Ball(0, 0, 0);
  rig.odometry.StartContact(0);
  EXPECT_FALSE(rig.Ball(50000, 10, 0)) << "valid without EE attitude and joints";
  EXPECT_EQ(rig.out.attitude_age_us, -1) << "attitude age with no attitude";
  rig.Attitude(60000, 0.0);
  EXPECT_FALSE(rig.Ball(100000, 20, 0)) << "valid without joints";
  rig.Joints(70000, 0.0, 0.0);
  EXPECT_TRUE(rig.Ball(150000, 30, 0)) << "valid with attitude and joints";
  EXPECT_EQ(rig.out.attitude_age_us, 90000) << "age of the held attitude";
  EXPECT_EQ(rig.out.joint_age_us, 80000) << "age of the held joints";
  EXPECT_EQ(rig.out.counts.joint_samples, 1) << "joint samples received";
}

TEST(OdometryContactTest, ResetForgetsEverything) {
  OdometryRig rig;
  rig.StartAtOrigin(0.0);
  rig.Ball(50000, 1000, 0);
  rig.odometry.Reset();
  EXPECT_EQ(rig.odometry.phase(), ContactPhase::kBeforeContact) << "phase after Reset";
  EXPECT_EQ(rig.odometry.t_contact_us(), -1) << "t_c after Reset";
  EXPECT_EQ(rig.odometry.output().p_SO.norm(), 0.0) << "|p_SO| after Reset";
  EXPECT_FALSE(rig.Ball(100000, 2000, 0)) << "valid after Reset (no contact, no inputs)";
  EXPECT_EQ(rig.out.counts.trackball_samples_dropped, 1) << "dropped samples after Reset";
}

}  // namespace
}  // namespace tacsim::estimator
