// Ideal counts of known TCP paths in S must come back out of the estimator within 1 mm per metre
// travelled (plus one count of quantisation); k_scale and phi_offset act as in the paper.

#include <gtest/gtest.h>

#include <cmath>
#include <vector>

#include "odometry_rig.h"

namespace tacsim::estimator {
namespace {

using odometry_test::kDeg;
using odometry_test::kK0;
using odometry_test::MakeTrace;
using odometry_test::OdometryRig;
using odometry_test::RunTrace;
using odometry_test::TraceSample;

constexpr double kPerMetre = 1e-3;  // allowed error per metre travelled

// returns the largest error seen; fails on the first sample out of the band
double ExpectTracks(OdometryRig* rig, const std::vector<TraceSample>& trace, const char* what) {
  double worst = 0.0;
  RunTrace(rig, trace, [&](const TraceSample& s, const EstimatorOutput& out) {
    ASSERT_TRUE(out.valid) << what << ": valid at t_us = " << s.t_us;
    const double error = (out.p_SO - s.p_SO_true).norm();
    worst = std::max(worst, error);
    ASSERT_LE(error, kPerMetre * s.path_length_m + kK0)
        << what << ": |p_SO - true| at t_us = " << s.t_us << " after " << s.path_length_m << " m";
    ASSERT_EQ(out.p_SO.y(), 0.0) << what << ": p_SO.y";
  });
  return worst;
}

TEST(OdometryPathTest, OneMetreLineAlongWallLeft) {
  OdometryRig rig;
  const auto trace = MakeTrace([](double t) { return Eigen::Vector3d(0.1 * t, 0, 0); },
                               [](double) { return 0.0; }, 10.0, true);
  ExpectTracks(&rig, trace, "1 m line along x_S");
  EXPECT_NEAR(rig.out.p_SO.x(), 1.0, 1e-3) << "p_SO.x after 1 m line";
  EXPECT_NEAR(rig.out.p_SO.z(), 0.0, 1e-3) << "p_SO.z after 1 m line";
  EXPECT_NEAR(rig.out.path_length_m, 1.0, 1e-3) << "odometry path length of the 1 m line";
  EXPECT_EQ(rig.out.counts.trackball_samples_integrated, 200)
      << "samples integrated over 10 s at 20 Hz";
}

TEST(OdometryPathTest, DiagonalLineWithTiltedPlate) {
  // 1 m at 30 deg above wall-left, plate rolled by a constant -20 deg
  OdometryRig rig;
  const double c = std::cos(30 * kDeg), s = std::sin(30 * kDeg);
  const auto trace =
      MakeTrace([&](double t) { return Eigen::Vector3d(0.1 * c * t, 0, 0.1 * s * t); },
                [](double) { return -20.0 * kDeg; }, 10.0, true);
  ExpectTracks(&rig, trace, "diagonal line, phi = -20 deg");
  EXPECT_NEAR(rig.out.p_SO.x(), c, 1e-3) << "p_SO.x after the diagonal line";
  EXPECT_NEAR(rig.out.p_SO.z(), s, 1e-3) << "p_SO.z after the diagonal line";
}

TEST(OdometryPathTest, CircleWithConstantHeading) {
  // r = 0.2 m circle through the origin at 0.1 m/s (one lap = 4 pi s), phi = +15 deg
  constexpr double kR = 0.2, kW = 0.1 / kR;
  const double lap_s = 2.0 * 3.14159265358979323846 / kW;
  OdometryRig rig;
  const auto trace = MakeTrace(
      [&](double t) {
        return Eigen::Vector3d(kR * std::cos(kW * t) - kR, 0, kR * std::sin(kW * t));
      },
      [](double) { return 15.0 * kDeg; }, std::round(lap_s * 20.0) / 20.0, true);
  ExpectTracks(&rig, trace, "circle, phi = 15 deg");
  EXPECT_NEAR(rig.out.path_length_m, 2.0 * 3.14159265358979323846 * kR, 2e-3)
      << "odometry path length of one lap";
}

TEST(OdometryPathTest, LineWhilePlateRollsNinetyDegreesSampleHeld) {
  // the plate rolls 0 -> 90 deg while the TCP moves 1 m along x_S; the heading is constant over
  // each sample interval, so only the count quantisation remains
  OdometryRig rig;
  const auto trace = MakeTrace([](double t) { return Eigen::Vector3d(0.1 * t, 0, 0); },
                               [](double t) { return 9.0 * kDeg * t; }, 10.0, true);
  ExpectTracks(&rig, trace, "line with phi 0 -> 90 deg (held)");
  EXPECT_NEAR(rig.out.p_SO.x(), 1.0, 1e-3) << "p_SO.x after the rolling-plate line";
  EXPECT_NEAR(rig.out.p_SO.z(), 0.0, 1e-3) << "p_SO.z after the rolling-plate line";
  // at the end the ball reports travel along -z_O only when phi = 90: check the counts did turn
  EXPECT_GT(trace.back().counts_z, 3000) << "z_O counts of the rolling-plate trace";
}

TEST(OdometryPathTest, LineWhilePlateRollsContinuously) {
  // phi 0 -> 10 deg over 10 s, integrated at 1 kHz: the 20 Hz zero-order hold costs
  // about rate * dt / 2 = 0.44 mm per metre
  OdometryRig rig;
  const auto trace = MakeTrace([](double t) { return Eigen::Vector3d(0.1 * t, 0, 0); },
                               [](double t) { return 1.0 * kDeg * t; }, 10.0, false);
  const double worst = ExpectTracks(&rig, trace, "line with phi 0 -> 10 deg (continuous)");
  EXPECT_GT(worst, 1e-4) << "the hold error is visible (the test can tell)";
}

TEST(OdometryPathTest, GatedMedianThreeKeepsASmoothPathOneSampleLate) {
  EstimatorParams params;
  params.median_window = 3;
  params.median_spike_counts = 3;
  OdometryRig rig(params);
  // rolling-plate line, then 5 samples at rest
  const auto trace =
      MakeTrace([](double t) { return Eigen::Vector3d(std::min(0.1 * t, 1.0), 0, 0); },
                [](double t) { return 9.0 * kDeg * std::min(t, 10.0); }, 10.25, true);
  const TraceSample* previous = nullptr;
  RunTrace(&rig, trace, [&](const TraceSample& s, const EstimatorOutput& out) {
    if (previous != nullptr) {
      // the centred median of a smooth signal is the sample one step back, with its heading
      ASSERT_LE((out.p_SO - previous->p_SO_true).norm(),
                kPerMetre * previous->path_length_m + 2 * kK0)
          << "p_SO one sample late with median 3 at t_us = " << s.t_us;
    }
    previous = &s;
  });
  EXPECT_NEAR(rig.out.p_SO.x(), 1.0, 1e-3) << "p_SO.x after the line and the stop, median 3";
  EXPECT_NEAR(rig.out.p_SO.z(), 0.0, 1e-3) << "p_SO.z after the line and the stop, median 3";
}

TEST(OdometryPathTest, PureMedianThreeBiasesQuantisedIncrements) {
  // 0.1 m/s at 20 Hz is 35.6 counts per sample: the rounded cumulative counts step by
  // 36, 35, 36, 35, 36 (178 per 5 samples); the median of 3 turns one 35 of every period into 36,
  // so the line reads 179 / 178 long: +5.6 mm per metre (paper median, known limitation)
  const auto trace =
      MakeTrace([](double t) { return Eigen::Vector3d(std::min(0.1 * t, 1.0), 0, 0); },
                [](double) { return 0.0; }, 10.5, true);
  EstimatorParams params;
  params.median_window = 3;
  OdometryRig pure(params);
  RunTrace(&pure, trace, nullptr);
  EXPECT_NEAR(pure.out.p_SO.x() - 1.0, 1.0 / 178.0, 1e-3)
      << "p_SO.x over-read of a 1 m line at 0.1 m/s with the pure median 3";
  params.median_spike_counts = 2;
  OdometryRig gated(params);
  RunTrace(&gated, trace, nullptr);
  EXPECT_NEAR(gated.out.p_SO.x(), 1.0, 1e-3) << "p_SO.x of the 1 m line with a 2-count spike gate";
}

TEST(OdometryPathTest, MedianThreeRemovesATickBurstAtRest) {
  for (int window : {1, 3}) {
    EstimatorParams params;
    params.median_window = window;
    params.median_spike_counts = 3;  // the gate keeps small increments only
    OdometryRig rig(params);
    rig.StartAtOrigin(0.0);
    // ball at rest, one sample carries a 500-count glitch on x_O
    const int64_t xs[] = {0, 0, 500, 500, 500, 500};
    for (int i = 0; i < 6; ++i) rig.Ball(50000 * (i + 1), xs[i], 0);
    const double expected = window == 1 ? 500 * kK0 : 0.0;
    EXPECT_NEAR(rig.out.p_SO.x(), expected, 1e-12)
        << "p_SO.x after a 500-count burst, window " << window;
  }
}

TEST(OdometryPathTest, KScaleCompensatesSlipAsThePaperSays) {
  // the ball slips: one count is 1.04 k0 of real travel, so raw odometry reads 1 / 1.04 m
  const auto trace = MakeTrace([](double t) { return Eigen::Vector3d(0.1 * t, 0, 0); },
                               [](double) { return 0.0; }, 10.0, true, 1.04 * kK0);
  OdometryRig raw;
  RunTrace(&raw, trace, nullptr);
  EXPECT_NEAR(raw.out.p_SO.x(), 1.0 / 1.04, 2e-4) << "p_SO.x after 1 m with k_scale 1 (0.9615 m)";
  EstimatorParams params;
  params.k_scale = 1.04;
  OdometryRig calibrated(params);
  RunTrace(&calibrated, trace, nullptr);
  EXPECT_NEAR(calibrated.out.p_SO.x(), 1.0, 2e-4) << "p_SO.x after 1 m with k_scale 1.04";
}

TEST(OdometryPathTest, PhiOffsetCancelsAHeadingBias) {
  // the EE IMU reads 1 deg low; 1 m along x_S
  auto trace = MakeTrace([](double t) { return Eigen::Vector3d(0.1 * t, 0, 0); },
                         [](double) { return 0.0; }, 10.0, true);
  for (TraceSample& s : trace) s.phi_rad -= 1.0 * kDeg;
  OdometryRig biased;
  RunTrace(&biased, trace, nullptr);
  // Ry(-1 deg) (1, 0, 0) = (cos 1, 0, sin 1): 17.45 mm off track, upward
  EXPECT_NEAR(biased.out.p_SO.z(), 0.0174524064, 2e-4) << "p_SO.z off track with a -1 deg bias";
  EstimatorParams params;
  params.phi_offset_deg = 1.0;
  OdometryRig corrected(params);
  RunTrace(&corrected, trace, nullptr);
  EXPECT_NEAR(corrected.out.p_SO.z(), 0.0, 2e-4) << "p_SO.z with phi_offset_deg = 1";
  EXPECT_NEAR(corrected.out.p_SO.x(), 1.0, 2e-4) << "p_SO.x with phi_offset_deg = 1";
  EXPECT_NEAR(corrected.out.heading_rad, 0.0, 1e-12) << "heading = phi_IMU + offset";
}

}  // namespace
}  // namespace tacsim::estimator
