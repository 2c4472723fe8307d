#include "control/distance_pid.h"

#include <gtest/gtest.h>

#include <cmath>

namespace tacsim::control {
namespace {

DistancePidParams Params(double kp, double ki, double kd) {
  DistancePidParams p;
  p.kp = kp;
  p.ki = ki;
  p.kd = kd;
  p.d_setpoint_m = -0.003;
  p.integral_limit_m = 0.05;
  p.output_limit_m = 0.10;
  p.period_s = 0.05;
  return p;
}

JointSample Joint(int64_t t_us, double d_m, double d_vel_mps = 0.0) {
  JointSample j;
  j.t_us = t_us;
  j.d_m = d_m;
  j.d_vel_mps = d_vel_mps;
  return j;
}

TEST(DistancePidTest, TooLittleCompressionMovesTheSetpointTowardTheWall) {
  // d = 0 (no compression), d_des = -3 mm: e = +3 mm.
  // u = -(Kp e + Ki e T) = -(8.5 * 0.003 + 0.3 * 0.003 * 0.05) = -0.025545 m along +y_S,
  // i.e. 25.5 mm toward the wall (-y_S)
  DistancePid pid(Params(8.5, 0.3, 2.0));
  pid.ObserveJoint(Joint(1, 0.0));
  EXPECT_NEAR(pid.Update(), -0.025545, 1e-12) << "offset along +y_S with too little compression";
  EXPECT_NEAR(pid.error_m(), 0.003, 1e-15) << "e = d - d_des";

  DistancePid pressed(Params(8.5, 0.3, 2.0));
  pressed.ObserveJoint(Joint(1, -0.006));
  EXPECT_NEAR(pressed.Update(), +0.025545, 1e-12)
      << "offset along +y_S with too much compression (must back off)";
}

TEST(DistancePidTest, DerivativeUsesTheMeanOfTheLastTwoDistinctJointSamples) {
  DistancePid pid(Params(0.0, 0.0, 2.0));
  pid.ObserveJoint(Joint(100, -0.003, 0.01));
  pid.ObserveJoint(Joint(200, -0.003, 0.03));
  pid.ObserveJoint(Joint(200, -0.003, 0.03));  // same sample seen twice: not a new velocity
  EXPECT_NEAR(pid.mean_velocity_mps(), 0.02, 1e-15) << "mean of 0.01 and 0.03";
  // d rising (decompressing) at 0.02 m/s: -Kd v = -0.04 m, toward the wall
  EXPECT_NEAR(pid.Update(), -0.04, 1e-15) << "D offset";
  pid.ObserveJoint(Joint(300, -0.003, 0.05));
  EXPECT_NEAR(pid.mean_velocity_mps(), 0.04, 1e-15) << "mean of 0.03 and 0.05";
}

TEST(DistancePidTest, CompatSignFlipsProportionalAndIntegralButNotDerivative) {
  // e = +3 mm, v = 0.01 m/s: P + I = 0.025545, D = -2.0 * 0.01 = -0.02
  DistancePidParams physical = Params(8.5, 0.3, 2.0);
  DistancePidParams compat = physical;
  compat.compat_sign = true;
  DistancePid a(physical);
  DistancePid b(compat);
  a.ObserveJoint(Joint(1, 0.0, 0.01));
  b.ObserveJoint(Joint(1, 0.0, 0.01));
  EXPECT_NEAR(a.Update(), -0.025545 - 0.02, 1e-12) << "physical sign";
  EXPECT_NEAR(b.Update(), +0.025545 - 0.02, 1e-12) << "authors' sign";
}

TEST(DistancePidTest, IntegralIsClampedAndUnwindsAtOnce) {
  // Ki = 0.3, e = +10 mm: Ki * e * T = 1.5e-4 m per tick; 2000 ticks would give 0.3 m unclamped
  DistancePid pid(Params(0.0, 0.3, 0.0));
  pid.ObserveJoint(Joint(1, 0.007));
  for (int i = 0; i < 2000; ++i) pid.Update();
  EXPECT_NEAR(pid.integral_term_m(), 0.05, 1e-15) << "|Ki I| bound (anti-windup)";
  EXPECT_NEAR(pid.offset_m(), -0.05, 1e-15) << "offset at the I bound";
  // the error reverses: the integral leaves the bound on the next tick
  pid.ObserveJoint(Joint(2, -0.013));
  EXPECT_NEAR(pid.Update(), -(0.05 - 1.5e-4), 1e-12) << "no wound-up integral to unwind";
}

TEST(DistancePidTest, OutputIsClampedAndResetClears) {
  DistancePid pid(Params(100.0, 0.0, 0.0));
  pid.ObserveJoint(Joint(1, 0.0));
  EXPECT_NEAR(pid.Update(), -0.10, 1e-15) << "output limit (100 * 3 mm = 0.3 m unclamped)";
  pid.ObserveJoint(Joint(2, -0.03));
  EXPECT_NEAR(pid.Update(), +0.10, 1e-15) << "output limit, other side";
  pid.Reset();
  EXPECT_EQ(pid.offset_m(), 0.0) << "offset after Reset";
  EXPECT_EQ(pid.integral_term_m(), 0.0) << "integral after Reset";
  EXPECT_EQ(pid.mean_velocity_mps(), 0.0) << "velocity history after Reset";
}

}  // namespace
}  // namespace tacsim::control
