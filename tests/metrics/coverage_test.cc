// Coverage on synthetic contact phases: a gap without odometry, lost compression, and the
// sensitivity to the "functional" ratio.

#include "metrics/coverage.h"

#include <gtest/gtest.h>

#include "metrics/run_metrics.h"
#include "synthetic_log.h"

namespace tacsim::metrics {
namespace {

// 1 m line; between s = 0.4 and 0.6 m the odometry moves at `gap_rate` of the true speed
std::vector<CoverageSample> LineWithGap(double gap_rate, double gap_d_m = -0.003) {
  std::vector<CoverageSample> samples;
  Eigen::Vector2d est = Eigen::Vector2d::Zero();
  const std::vector<Eigen::Vector2d> truth = test::Line(1.0);
  for (size_t i = 0; i < truth.size(); ++i) {
    CoverageSample s;
    s.p_true = truth[i];
    const bool in_gap = truth[i].x() > 0.4 && truth[i].x() <= 0.6;
    if (i > 0) est += (in_gap ? gap_rate : 1.0) * (truth[i] - truth[i - 1]);
    s.p_est = est;
    s.d_m = in_gap ? gap_d_m : -0.003;
    s.est_valid = true;
    samples.push_back(s);
  }
  return samples;
}

TEST(CoverageTest, TwentyPercentGapWithoutOdometryGivesEightyPercentCoverage) {
  const double coverage = CoveragePct(LineWithGap(0.0), CoverageParams{});
  EXPECT_NEAR(coverage, 80.0, 2.5) << "coverage_pct with a 0.2 m dead stretch in 1 m";
  EXPECT_NEAR(CoveragePct(LineWithGap(1.0), CoverageParams{}), 100.0, 1e-9)
      << "coverage_pct without a gap";
}

TEST(CoverageTest, LostCompressionIsNotFunctionalEvenWhenTheOdometryMoves) {
  // d = 0 (no compression) in the gap although the estimate follows the truth
  EXPECT_NEAR(CoveragePct(LineWithGap(1.0, 0.0), CoverageParams{}), 80.0, 2.5)
      << "coverage_pct with 0.2 m uncompressed";
}

TEST(CoverageTest, CompressionThresholdIsOneMillimetre) {
  // the odometry follows the truth everywhere; only the compression in the 0.2 m stretch varies.
  // More than 1 mm compressed is functional (1.5 and 2.0 mm); 0.8 mm is not.
  EXPECT_EQ(CoverageParams{}.min_compression_m, 0.001) << "default coverage compression threshold";
  EXPECT_NEAR(CoveragePct(LineWithGap(1.0, -0.0015), CoverageParams{}), 100.0, 1e-9)
      << "coverage_pct with 0.2 m compressed by 1.5 mm (> 1 mm: covered)";
  EXPECT_NEAR(CoveragePct(LineWithGap(1.0, -0.0020), CoverageParams{}), 100.0, 1e-9)
      << "coverage_pct with 0.2 m compressed by 2.0 mm (> 1 mm: covered)";
  EXPECT_NEAR(CoveragePct(LineWithGap(1.0, -0.0008), CoverageParams{}), 80.0, 2.5)
      << "coverage_pct with 0.2 m compressed by 0.8 mm (< 1 mm: not covered)";
}

TEST(CoverageTest, RunMetricsCoverageUsesTheOneMillimetreThreshold) {
  // the same through ComputeRunMetrics' default configuration: a whole run compressed by 1.5 mm
  // is covered, one at 0.8 mm is not
  const std::vector<Eigen::Vector2d> truth = test::Line(1.0);
  for (const double d_m : {-0.0015, -0.0008}) {
    test::SyntheticOptions o;
    o.d_m = d_m;
    const std::vector<LogRow> rows = test::MakeLog(truth, truth, o);
    const RunMetrics m =
        ComputeRunMetrics(rows, PhaseTimesFromLog(rows), EeGeometry{}, MetricsConfig{});
    EXPECT_NEAR(m.coverage_pct, d_m < -0.001 ? 100.0 : 0.0, 1e-6)
        << "coverage_pct of a run compressed by " << -1000.0 * d_m << " mm";
  }
}

TEST(CoverageTest, RatioSensitivityBracketsAPartlySlippingStretch) {
  // the odometry sees 60 % of the gap's length: functional at ratio 0.25 and 0.5, not at 0.75
  const std::vector<CoverageSample> samples = LineWithGap(0.6);
  CoverageParams params;
  params.min_ratio = 0.25;
  EXPECT_NEAR(CoveragePct(samples, params), 100.0, 1e-9) << "coverage_pct at ratio 0.25";
  params.min_ratio = 0.5;
  EXPECT_NEAR(CoveragePct(samples, params), 100.0, 1e-9) << "coverage_pct at ratio 0.5";
  params.min_ratio = 0.75;
  EXPECT_NEAR(CoveragePct(samples, params), 80.0, 2.5) << "coverage_pct at ratio 0.75";
}

TEST(CoverageTest, RunMetricsReportCoverageAndItsSensitivity) {
  const std::vector<Eigen::Vector2d> truth = test::Line(1.0);
  std::vector<Eigen::Vector2d> estimate;
  Eigen::Vector2d est = Eigen::Vector2d::Zero();
  for (size_t i = 0; i < truth.size(); ++i) {
    if (i > 0)
      est += (truth[i].x() > 0.4 && truth[i].x() <= 0.6 ? 0.6 : 1.0) * (truth[i] - truth[i - 1]);
    estimate.push_back(est);
  }
  const std::vector<LogRow> rows = test::MakeLog(truth, estimate);
  const RunMetrics m =
      ComputeRunMetrics(rows, PhaseTimesFromLog(rows), EeGeometry{}, MetricsConfig{});
  EXPECT_NEAR(m.coverage_pct, 100.0, 1e-6) << "coverage_pct (ratio 0.5)";
  ASSERT_EQ(m.coverage_sensitivity.size(), 2u);
  EXPECT_EQ(m.coverage_sensitivity[0].min_ratio, 0.25);
  EXPECT_NEAR(m.coverage_sensitivity[0].coverage_pct, 100.0, 1e-6) << "coverage at ratio 0.25";
  EXPECT_EQ(m.coverage_sensitivity[1].min_ratio, 0.75);
  EXPECT_NEAR(m.coverage_sensitivity[1].coverage_pct, 80.0, 2.5) << "coverage at ratio 0.75";
}

TEST(CoverageTest, FunctionalIncrementsMarkTheCoveredWindowsAndTheirShareIsTheCoverage) {
  const std::vector<CoverageSample> samples = LineWithGap(0.0);
  const std::vector<bool> functional = FunctionalIncrements(samples, CoverageParams{});
  ASSERT_EQ(functional.size(), samples.size());
  EXPECT_FALSE(functional[0]) << "no increment before the first sample";
  double covered = 0.0, total = 0.0;
  for (size_t i = 1; i < samples.size(); ++i) {
    const double step = (samples[i].p_true - samples[i - 1].p_true).norm();
    total += step;
    covered += functional[i] ? step : 0.0;
    // well inside the dead stretch and well outside it
    const double x = samples[i].p_true.x();
    if (x > 0.45 && x < 0.55) {
      EXPECT_FALSE(functional[i]) << "x " << x << " in the dead stretch";
    }
    if (x < 0.35) {
      EXPECT_TRUE(functional[i]) << "x " << x << " before the dead stretch";
    }
  }
  EXPECT_NEAR(100.0 * covered / total, CoveragePct(samples, CoverageParams{}), 1e-9)
      << "functional share of the path = coverage_pct";
}

}  // namespace
}  // namespace tacsim::metrics
