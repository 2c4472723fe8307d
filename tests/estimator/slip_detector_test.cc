// Dual-ball slip detector on hand-computed cases: both balls rolling, one ball slipping,
// pure rotation about the pivot, and count quantisation near the threshold.

#include "estimator/slip_detector.h"

#include <gtest/gtest.h>

#include <cmath>

namespace tacsim::estimator {
namespace {

// by hand: pi * 0.019 / 425 and pi * 0.013 / 300
constexpr double kK0 = 1.4044767157224959e-4;
constexpr double kK1 = 1.3613568165555769e-4;

SlipDetectorParams Params() {
  SlipDetectorParams p;
  p.k_x19_m_per_count = kK0;
  p.k_x13_m_per_count = kK1;
  // mirrored about the pivot: the X19 tip 2 cm to the right of it (x_E = -0.02), the X13 2 cm
  // to its left, so the X13 contact is 4 cm along +x_O from O
  p.x13_offset_x_m = 0.04;
  p.margin_counts = 3.0;
  p.ratio = 0.15;
  p.rotation_uncertainty = 0.2;
  p.noise_m_per_sqrtm = 0.0;  // the noise term has its own case
  return p;
}

TEST(SlipDetectorTest, BothRollingAgree) {
  // 5 mm along x_O: X19 0.005 / k0 = 35.6 -> 36 counts, X13 0.005 / k1 = 36.7 -> 37 counts
  const SlipDecision d = DetectSlip(Params(), 36, 0, 37, 0, 0.0);
  EXPECT_EQ(d.flag, SlipFlag::kNone) << "flag with both balls rolling 5 mm";
  EXPECT_DOUBLE_EQ(d.x19_O_m.x(), 36 * kK0) << "X19 travel x";
  EXPECT_DOUBLE_EQ(d.x13_O_m.x(), 37 * kK1) << "X13 travel x";
  EXPECT_DOUBLE_EQ(d.fused_O_m.x(), 36 * kK0) << "fused travel = the X19's when consistent";
  // tol = 3 k0 + 0.15 * 36 k0 (the longer)
  EXPECT_NEAR(d.tolerance_m, 3 * kK0 + 0.15 * 36 * kK0, 1e-15) << "tolerance";
}

TEST(SlipDetectorTest, NoiseTermGrowsWithTheSquareRootOfTheTravel) {
  SlipDetectorParams p = Params();
  p.noise_m_per_sqrtm = 0.004;
  p.ratio = 0.0;
  // 36 k0 = 5.056 mm: tol = 3 k0 + 0.004 sqrt(2 * 5.056e-3) = 0.4213 + 0.4022 mm
  const SlipDecision d = DetectSlip(p, 36, 0, 0, 0, 0.0);
  EXPECT_NEAR(d.tolerance_m, 3 * kK0 + 0.004 * std::sqrt(2 * 36 * kK0), 1e-15) << "tolerance";
  // X13 37 counts = 5.037 mm: tol = 0.4213 + 0.004 sqrt(2 * 5.037e-3) = 0.8228 mm, so the X19
  // is flagged below 4.214 mm = 30.0 counts: 29 counts (4.073 mm) is, 31 (4.354 mm) is not
  EXPECT_EQ(DetectSlip(p, 29, 0, 37, 0, 0.0).flag, SlipFlag::kX19) << "29 of 37 counts";
  EXPECT_EQ(DetectSlip(p, 31, 0, 37, 0, 0.0).flag, SlipFlag::kNone) << "31 of 37 counts";
}

TEST(SlipDetectorTest, SensingBallSlippingUsesTheSecondBall) {
  // X19 stands still while the plate slides it 5 mm; X13 rolls 37 counts
  const SlipDecision d = DetectSlip(Params(), 0, 0, 37, 0, 0.0);
  EXPECT_EQ(d.flag, SlipFlag::kX19) << "flag with X19 at 0 counts, X13 at 37";
  EXPECT_NEAR(d.fused_O_m.x(), 37 * kK1, 1e-15) << "fused travel x = X13's 37 k1";
  EXPECT_NEAR(d.fused_O_m.y(), 0.0, 1e-15) << "fused travel z";
  // half the rolling lost along z: 18 of 37 counts, diagonal motion of X13
  const SlipDecision half = DetectSlip(Params(), 13, 13, 26, 26, 0.0);
  EXPECT_EQ(half.flag, SlipFlag::kX19) << "flag with X19 at half the X13 travel";
}

TEST(SlipDetectorTest, SecondBallSlippingKeepsTheSensingBall) {
  const SlipDecision d = DetectSlip(Params(), -36, 0, -5, 0, 0.0);
  EXPECT_EQ(d.flag, SlipFlag::kX13) << "flag with X13 at 5 of ~37 counts";
  EXPECT_DOUBLE_EQ(d.fused_O_m.x(), -36 * kK0) << "fused = X19";
}

TEST(SlipDetectorTest, SignsOfTheSecondBallMounting) {
  SlipDetectorParams p = Params();
  p.x13_sign_x = -1;
  p.x13_sign_z = -1;
  // X13 mounted with both axes reversed reads (-37, -10) for the X19's (36, 10)
  const SlipDecision d = DetectSlip(p, 0, 0, -37, -10, 0.0);
  EXPECT_EQ(d.flag, SlipFlag::kX19) << "flag";
  EXPECT_NEAR(d.fused_O_m.x(), 37 * kK1, 1e-15) << "fused x in O axes (sign applied)";
  EXPECT_NEAR(d.fused_O_m.y(), 10 * kK1, 1e-15) << "fused z in O axes (sign applied)";
}

TEST(SlipDetectorTest, PureRotationAboutThePivot) {
  // the plate turns dphi = 0.05 rad about the wall normal through the pivot (midway between the
  // balls): X19 at x = -2 cm from it moves dphi e_y x (-0.02, 0, 0) = (0, 0, +1 mm) -> 7.12 -> 7
  // counts; X13 at +2 cm moves -1 mm -> -7.35 -> -7 counts. Moved to O (r_x = +0.04):
  // -7 k1 + dphi 0.04 = +1.047 mm, the X19's 7 k0 = 0.983 mm within quantisation.
  const double dphi = 0.05;
  const SlipDecision d = DetectSlip(Params(), 0, 7, 0, -7, dphi);
  EXPECT_EQ(d.flag, SlipFlag::kNone) << "flag on a pure rotation";
  EXPECT_NEAR(d.x13_O_m.y(), -7 * kK1 + 0.04 * dphi, 1e-15) << "X13 travel moved to O";
  EXPECT_NEAR(d.x13_O_m.y(), d.x19_O_m.y(), 1.5 * kK0) << "both describe O within quantisation";
  EXPECT_DOUBLE_EQ(d.fused_O_m.y(), 7 * kK0) << "fused = X19";
}

TEST(SlipDetectorTest, RotationTermPreventsAFalseAlarm) {
  // 5 mm up plus 0.05 rad about the pivot: X19 6 mm -> 42.7 -> 43 counts, X13 4 mm -> 29 counts
  const SlipDecision d = DetectSlip(Params(), 0, 43, 0, 29, 0.05);
  EXPECT_EQ(d.flag, SlipFlag::kNone) << "flag with the rotation accounted for";
  EXPECT_NEAR(d.x13_O_m.y(), 29 * kK1 + 0.002, 1e-15) << "X13 moved to O: 3.948 + 2 mm";
  SlipDetectorParams balls_at_one_point = Params();
  balls_at_one_point.x13_offset_x_m = 0.0;
  EXPECT_EQ(DetectSlip(balls_at_one_point, 0, 43, 0, 29, 0.05).flag, SlipFlag::kX13)
      << "without the rotation term the 2 mm difference looks like X13 slip";
}

TEST(SlipDetectorTest, QuantisationNeverTriggersWithoutSlip) {
  // both balls roll the same true travel from arbitrary sub-count remainders: every increment is
  // within a count of the truth on each axis; sweep slow travels where the margin dominates
  int samples = 0;
  for (double travel_mm = 0.0; travel_mm <= 3.0; travel_mm += 0.05) {
    for (double angle = 0.0; angle < 6.28; angle += 0.7) {
      for (double r0 = -0.49; r0 < 0.5; r0 += 0.14) {
        for (double r1 = -0.49; r1 < 0.5; r1 += 0.14) {
          const double tx = 1e-3 * travel_mm * std::cos(angle);
          const double tz = 1e-3 * travel_mm * std::sin(angle);
          const auto counts = [](double remainder, double travel, double k) {
            return std::llround(remainder + travel / k) - std::llround(remainder);
          };
          const SlipDecision d = DetectSlip(Params(), counts(r0, tx, kK0), counts(r1, tz, kK0),
                                            counts(r1, tx, kK1), counts(r0, tz, kK1), 0.0);
          ASSERT_EQ(d.flag, SlipFlag::kNone)
              << "false alarm at travel " << travel_mm << " mm, angle " << angle
              << " rad, remainders " << r0 << " / " << r1;
          ++samples;
        }
      }
    }
  }
  EXPECT_GT(samples, 10000) << "cases swept";
}

TEST(SlipDetectorTest, ThresholdJustAboveQuantisation) {
  // X13 10 counts = 1.361 mm; tol = 3 k0 + 0.15 * 1.361 mm = 0.626 mm: X19 must read below
  // 0.735 mm = 5.2 counts to be flagged
  EXPECT_EQ(DetectSlip(Params(), 5, 0, 10, 0, 0.0).flag, SlipFlag::kX19) << "5 of 10 counts";
  EXPECT_EQ(DetectSlip(Params(), 6, 0, 10, 0, 0.0).flag, SlipFlag::kNone) << "6 of 10 counts";
  // at rest both read nothing
  EXPECT_EQ(DetectSlip(Params(), 0, 0, 0, 0, 0.0).flag, SlipFlag::kNone) << "at rest";
  EXPECT_EQ(DetectSlip(Params(), 0, 0, 2, 1, 0.0).flag, SlipFlag::kNone) << "2.2 counts jitter";
}

}  // namespace
}  // namespace tacsim::estimator
