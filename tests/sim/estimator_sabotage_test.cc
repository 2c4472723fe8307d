// The regression self-test's estimator defects live in the simulator, not in the estimator:
// each changes only what the estimator is given, and kNone changes nothing.

#include "sim/estimator_sabotage.h"

#include <gtest/gtest.h>

#include <cmath>

#include "core/rotation.h"
#include "estimator/tactile_odometry.h"

namespace tacsim::sim {
namespace {

// one sample of rolling in contact: joints, attitude and 100 counts along x
estimator::EstimatorOutput Roll(EstimatorSabotage sabotage) {
  estimator::EstimatorParams params;
  params.phi_offset_deg = 1.0;
  estimator::TactileOdometry odometry(SabotagedParams(params, sabotage));
  JointSample joints;
  joints.d_m = -0.01;
  joints.theta_rad = 0.2;
  joints.theta_vel_radps = 0.05;
  odometry.OnJoints(SabotagedJoints(joints, sabotage));
  odometry.OnEeAttitude(AttitudeSample{});
  odometry.StartContact(0);
  odometry.OnTrackball(TrackballSample{1000, 0, 0}, nullptr);
  estimator::EstimatorOutput out;
  odometry.OnTrackball(TrackballSample{51000, 100, 0}, &out);
  return out;
}

TEST(EstimatorSabotage, NoneLeavesParamsAndJointsAsTheyAre) {
  estimator::EstimatorParams params;
  params.k_scale = 1.04;
  params.phi_offset_deg = 1.0;
  const estimator::EstimatorParams same = SabotagedParams(params, EstimatorSabotage::kNone);
  EXPECT_EQ(same.k_scale, params.k_scale);
  EXPECT_EQ(same.phi_offset_deg, params.phi_offset_deg);
  JointSample joints;
  joints.theta_rad = 0.3;
  EXPECT_EQ(SabotagedJoints(joints, EstimatorSabotage::kNone).theta_rad, 0.3);
}

TEST(EstimatorSabotage, ThetaSignFlipsTheYawTheEstimatorSees) {
  const estimator::EstimatorOutput good = Roll(EstimatorSabotage::kNone);
  const estimator::EstimatorOutput bad = Roll(EstimatorSabotage::kThetaSign);
  EXPECT_NEAR(good.yaw_SB_rad, -0.2, 1e-12) << "paper eq 1: gamma_SB = -theta";
  EXPECT_NEAR(bad.yaw_SB_rad, 0.2, 1e-12) << "theta_sign must flip gamma_SB";
  EXPECT_GT((good.p_SB - bad.p_SB).norm(), 1e-3) << "theta_sign must move p_SB (eq 5)";
  EXPECT_EQ(good.p_SO, bad.p_SO) << "theta_sign must not touch the TCP track (eqs 3-4)";
}

TEST(EstimatorSabotage, KScaleMakesTheTrackball5PercentLonger) {
  const double good = Roll(EstimatorSabotage::kNone).p_SO.norm();
  const double bad = Roll(EstimatorSabotage::kKScale5Pct).p_SO.norm();
  EXPECT_NEAR(bad / good, 1.05, 1e-12);
}

TEST(EstimatorSabotage, PhiOffsetTurnsTheHeadingBy2Deg) {
  const estimator::EstimatorOutput good = Roll(EstimatorSabotage::kNone);
  const estimator::EstimatorOutput bad = Roll(EstimatorSabotage::kPhiOffset2Deg);
  EXPECT_NEAR(bad.heading_rad - good.heading_rad, 2.0 * kDegToRad, 1e-12);
}

}  // namespace
}  // namespace tacsim::sim
