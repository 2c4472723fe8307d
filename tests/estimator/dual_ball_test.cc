// TactileOdometry with fusion = dual_ball: the X13 replaces a slipping X19, the paper
// mode ignores the X13 bit for bit, and the flag is reported per sample.

#include <gtest/gtest.h>

#include <cmath>
#include <cstring>

#include "odometry_rig.h"

namespace tacsim::estimator {
namespace {

using odometry_test::kK0;
constexpr double kK1 = 1.3613568165555769e-4;  // pi * 0.013 / 300, by hand

// feeds both balls one 20 Hz sample; phi held at the sample time
struct DualRig {
  explicit DualRig(const EstimatorParams& params) : odometry(params) {
    JointSample joints;
    odometry.OnJoints(joints);
  }
  void Sample(int64_t t_us, double phi_rad, int64_t x19_x, int64_t x19_z, int64_t x13_x,
              int64_t x13_z) {
    AttitudeSample attitude;
    attitude.t_us = t_us;
    attitude.phi_rad = phi_rad;
    odometry.OnEeAttitude(attitude);
    TrackballSample a{t_us, x19_x, x19_z};
    TrackballSample b{t_us, x13_x, x13_z};
    odometry.OnTrackballs(a, b, &out);
  }
  TactileOdometry odometry;
  EstimatorOutput out;
};

EstimatorParams Dual() {
  EstimatorParams p;
  p.fusion = "dual_ball";
  return p;
}

// both balls roll 0.1 m/s along x_S for 2 s; the X19 loses its traction for the first half of
// every 0.2 s (4 samples: 2 slipping) like the slip fault at severity 0.5
TEST(DualBallOdometryTest, SlippingSensingBallIsReplacedByTheSecond) {
  DualRig dual(Dual());
  DualRig paper(EstimatorParams{});
  dual.Sample(0, 0.0, 0, 0, 0, 0);
  paper.Sample(0, 0.0, 0, 0, 0, 0);
  dual.odometry.StartContact(0);
  paper.odometry.StartContact(0);
  double x19_m = 0.0, x13_m = 0.0;
  int flagged = 0;
  for (int i = 1; i <= 40; ++i) {
    const bool slipping = (i - 1) % 4 < 2;
    if (!slipping) x19_m += 0.005;
    x13_m += 0.005;
    const int64_t c19 = std::llround(x19_m / kK0), c13 = std::llround(x13_m / kK1);
    dual.Sample(50000 * i, 0.0, c19, 0, c13, 0);
    paper.Sample(50000 * i, 0.0, c19, 0, c13, 0);
    EXPECT_EQ(dual.out.slip, slipping ? SlipFlag::kX19 : SlipFlag::kNone)
        << "slip flag at sample " << i;
    EXPECT_EQ(paper.out.slip, SlipFlag::kNone) << "paper mode never flags (sample " << i << ")";
    flagged += dual.out.slip != SlipFlag::kNone ? 1 : 0;
  }
  EXPECT_EQ(flagged, 20) << "flagged samples";
  // true travel 0.2 m: the paper reads the X19's 0.1 m, the fusion within 2 counts of 0.2 m
  EXPECT_NEAR(paper.out.p_SO.x(), 0.1, kK0) << "paper p_SO.x (half the path lost)";
  EXPECT_NEAR(dual.out.p_SO.x(), 0.2, 2 * kK0) << "dual_ball p_SO.x";
  EXPECT_NEAR(dual.out.p_SO.z(), 0.0, 1e-12) << "dual_ball p_SO.z";
}

TEST(DualBallOdometryTest, RotationAboutThePivotIsNotSlip) {
  // the plate turns on the wall at 0.5 rad/s while O moves 0.1 m/s up: the X13 contact (mirrored
  // about the pivot: r_x = -2 p_EO.x = +4.088 cm from O) moves dphi r_x = 1.02 mm per sample less
  // along z_O than O (dphi e_y x r = (0, 0, -dphi r_x))
  const double r_x = -2.0 * EstimatorParams{}.geometry.p_EO_m.x();
  ASSERT_NEAR(r_x, 0.04088, 1e-12) << "X13 offset from O";
  DualRig dual(Dual());
  dual.Sample(0, 0.0, 0, 0, 0, 0);
  dual.odometry.StartContact(0);
  double x19_z = 0.0, x13_z = 0.0;
  for (int i = 1; i <= 20; ++i) {
    const double dphi = 0.025;
    x19_z += 0.005;
    x13_z += 0.005 - r_x * dphi;
    dual.Sample(50000 * i, dphi * i, 0, std::llround(x19_z / kK0), 0, std::llround(x13_z / kK1));
    EXPECT_EQ(dual.out.slip, SlipFlag::kNone) << "flag at sample " << i;
  }
}

TEST(DualBallOdometryTest, PaperModeIgnoresTheSecondBallBitForBit) {
  // fusion none: OnTrackballs(x19, anything) == OnTrackball(x19)
  EstimatorParams params;
  params.median_window = 3;
  TactileOdometry a(params), b(params);
  EstimatorOutput oa, ob;
  JointSample joints;
  a.OnJoints(joints);
  b.OnJoints(joints);
  for (int i = 0; i < 60; ++i) {
    AttitudeSample att;
    att.t_us = 50000 * i;
    att.phi_rad = 0.01 * i;
    a.OnEeAttitude(att);
    b.OnEeAttitude(att);
    if (i == 2) {
      a.StartContact(att.t_us);
      b.StartContact(att.t_us);
    }
    const TrackballSample x19{att.t_us, 31 * i, -7 * i + (i % 3)};
    const TrackballSample x13{att.t_us, 3 * i, 900 * i};
    a.OnTrackball(x19, &oa);
    b.OnTrackballs(x19, x13, &ob);
    ASSERT_EQ(std::memcmp(oa.p_SO.data(), ob.p_SO.data(), sizeof(double) * 3), 0)
        << "p_SO bits at sample " << i;
    ASSERT_EQ(oa.slip, ob.slip) << "flag at sample " << i;
  }
}

TEST(DualBallOdometryTest, FlagOnlyOnIntegratedSamples) {
  DualRig dual(Dual());
  dual.Sample(0, 0.0, 0, 0, 0, 0);
  dual.Sample(50000, 0.0, 0, 0, 100, 0);  // before contact: dropped, never flagged
  EXPECT_EQ(dual.out.slip, SlipFlag::kNone) << "flag before contact";
  dual.odometry.StartContact(50000);
  dual.Sample(100000, 0.0, 0, 0, 140, 0);
  EXPECT_EQ(dual.out.slip, SlipFlag::kX19) << "flag in contact, X19 still, X13 40 counts";
  EXPECT_NEAR(dual.out.p_SO.x(), 40 * kK1, 1e-12) << "p_SO.x from the X13's 40 counts";
}

TEST(DualBallOdometryTest, InvalidParametersAreNamed) {
  EstimatorParams p = Dual();
  p.fusion = "triple";
  EXPECT_NE(TactileOdometry::ValidateParams(p).find("fusion"), std::string::npos) << "fusion";
  p = Dual();
  p.second_sign_z = 0;
  EXPECT_NE(TactileOdometry::ValidateParams(p).find("second_sign"), std::string::npos) << "sign";
  p = Dual();
  p.slip_ratio = 1.0;
  EXPECT_NE(TactileOdometry::ValidateParams(p).find("slip_ratio"), std::string::npos) << "ratio";
  p = Dual();
  p.second_counts_per_rev = 0;
  EXPECT_NE(TactileOdometry::ValidateParams(p).find("second_counts_per_rev"), std::string::npos)
      << "counts";
}

}  // namespace
}  // namespace tacsim::estimator
