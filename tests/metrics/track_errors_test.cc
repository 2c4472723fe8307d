// On-track and off-track errors (eqs 18-20) and the segmentation on synthetic paths whose error is
// known by construction: a scaled estimate gives a constant on-track error, a rotated one a
// constant off-track error, at every segment length.

#include "metrics/track_errors.h"

#include <gtest/gtest.h>

#include <cmath>

#include "metrics/run_metrics.h"
#include "synthetic_log.h"

namespace tacsim::metrics {
namespace {

using test::kDeg;

const std::vector<double> kLengths{0.05, 0.1, 0.2, 0.25, 0.3, 0.5, 0.75, 1.0};

// a wavy path: a line plus a vertical sine, so segments are not straight
std::vector<Eigen::Vector2d> WavyPath() {
  return test::SamplePath(
      [](double t) -> Eigen::Vector2d {
        return {0.1 * t, 0.05 * std::sin(2.0 * kPi * 0.1 * t / 0.5)};
      },
      25.0);
}

TEST(TrackErrorsTest, EstimateScaledBy096GivesPlusFourPercentOnTrackAtEveryLength) {
  const std::vector<Eigen::Vector2d> truth = WavyPath();
  std::vector<Eigen::Vector2d> estimate;
  for (const auto& p : truth) estimate.push_back(0.96 * p);
  for (double l : kLengths) {
    const std::vector<SegmentError> segments = SegmentErrors(truth, estimate, l);
    ASSERT_FALSE(segments.empty()) << "segments of " << l << " m";
    for (const SegmentError& e : segments) {
      EXPECT_NEAR(e.on_track_pct(), 4.0, 1e-9) << "on_track_pct at l = " << l;
      EXPECT_NEAR(e.off_track_pct(), 0.0, 1e-9) << "off_track_pct of a scaled path at l = " << l;
    }
  }
}

TEST(TrackErrorsTest, EstimateRotatedByOneDegreeGivesTanOneDegreeOffTrack) {
  // sign: the estimate turned by +1 deg about +y_S (counter-clockwise seen from the UAV) -> +
  const std::vector<Eigen::Vector2d> truth = test::Line(1.5, 0.1, 20.0);
  std::vector<Eigen::Vector2d> ccw, cw;
  for (const auto& p : truth) {
    ccw.push_back(test::RotateAboutWallNormal(p, 1.0 * kDeg));
    cw.push_back(test::RotateAboutWallNormal(p, -1.0 * kDeg));
  }
  const double expected = std::tan(1.0 * kDeg) * 100.0;
  for (double l : kLengths) {
    for (const SegmentError& e : SegmentErrors(truth, ccw, l)) {
      EXPECT_NEAR(e.off_track_pct(), expected, 1e-9) << "off_track_pct (+1 deg) at l = " << l;
      EXPECT_NEAR(e.angle_rad, 1.0 * kDeg, 1e-12) << "segment angle at l = " << l;
      EXPECT_NEAR(e.on_track_pct(), 0.0, 1e-9) << "on_track_pct of a rotated path at l = " << l;
    }
    for (const SegmentError& e : SegmentErrors(truth, cw, l)) {
      EXPECT_NEAR(e.off_track_pct(), -expected, 1e-9) << "off_track_pct (-1 deg) at l = " << l;
    }
  }
}

TEST(TrackErrorsTest, OnTrackErrorOfATooShortOdometryIsPositive) {
  // eq 19: L_true - L_odom > 0 when the odometry is short (slip)
  const std::vector<Eigen::Vector2d> truth = test::Line(0.5);
  std::vector<Eigen::Vector2d> estimate;
  for (const auto& p : truth) estimate.push_back(0.5 * p);
  for (const SegmentError& e : SegmentErrors(truth, estimate, 0.1)) {
    EXPECT_NEAR(e.on_track_m, 0.5 * e.length_true_m, 1e-12) << "on_track_m";
  }
}

TEST(TrackErrorsTest, SegmentsAreConsecutiveAndTheTrailingPartialIsDropped) {
  // 5.5 mm per sample: a 0.1 m segment ends at the first sample with s - s_a >= 0.1 m, i.e.
  // after 19 increments (0.1045 m); 187 increments hold 9 segments and a dropped rest of 16
  const std::vector<Eigen::Vector2d> truth = test::Line(1.03, 0.11);
  ASSERT_EQ(truth.size(), 188u);
  const std::vector<SegmentError> segments = SegmentErrors(truth, truth, 0.1);
  ASSERT_EQ(segments.size(), 9u) << "9 whole segments, the partial rest dropped";
  for (size_t i = 0; i < segments.size(); ++i) {
    EXPECT_GE(segments[i].length_true_m, 0.1) << "segment " << i << " reaches l";
    EXPECT_EQ(segments[i].end - segments[i].begin, 19u) << "segment " << i << " samples";
    EXPECT_LT(segments[i].length_true_m - 0.0055, 0.1) << "segment " << i << " ends at the first "
                                                       << "sample past l";
    if (i > 0) {
      EXPECT_EQ(segments[i].begin, segments[i - 1].end) << "consecutive segments";
    }
  }
  EXPECT_EQ(segments.front().begin, 0u);
  EXPECT_TRUE(SegmentErrors(truth, truth, 2.0).empty()) << "no segment longer than the path";
}

TEST(TrackErrorsTest, AngleIsUndefinedWhenTheOdometryDidNotMove) {
  const std::vector<Eigen::Vector2d> truth = test::Line(0.3);
  const std::vector<Eigen::Vector2d> frozen(truth.size(), Eigen::Vector2d::Zero());
  for (const SegmentError& e : SegmentErrors(truth, frozen, 0.1)) {
    EXPECT_FALSE(e.angle_defined);
    EXPECT_NEAR(e.on_track_pct(), 100.0, 1e-9) << "on_track_pct of a dead odometry";
  }
  const std::vector<SegmentError> segments = SegmentErrors(truth, frozen, 0.1);
  const std::vector<TrackErrorSummary> s = SummarizeTrackErrors(segments, {0.1});
  EXPECT_EQ(s[0].on_track_pct.count, 3) << "on-track counts every segment";
  EXPECT_EQ(s[0].off_track_pct.count, 0) << "off-track skips undefined angles";
}

TEST(TrackErrorsTest, SignedAngleFollowsTheRightHandAboutTheWallNormal) {
  // x_S rotated by Ry(+a) is (cos a, -sin a) in (x, z): +a
  const Eigen::Vector2d x(1, 0);
  EXPECT_NEAR(SignedAngleAboutWallNormal(x, test::RotateAboutWallNormal(x, 0.3)), 0.3, 1e-15);
  EXPECT_NEAR(SignedAngleAboutWallNormal(x, Eigen::Vector2d(0, 1)), -kPi / 2, 1e-15)
      << "x_S -> z_S is a negative turn about +y_S";
}

}  // namespace
}  // namespace tacsim::metrics
