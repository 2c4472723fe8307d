// Unit: `expect_batch:` bands on the statistics a batch report pools over a scenario's trials.
// The runs are built with known segment errors, pooled by BuildReport and written by ReportJson
// (the summary.json layout `tacsim check` reads), so the expected pooled percentiles follow by
// hand from the linear-interpolation rule of metrics/statistics.h.
#include "metrics/batch_expect_check.h"

#include <gtest/gtest.h>

#include <cmath>

#include "metrics/report.h"

namespace tacsim::metrics {
namespace {

// a 0.1 m segment whose odometry is `on_pct` % short and turned so that the off-track error is
// `off_pct` % of the true chord
SegmentError Segment(double on_pct, double off_pct) {
  SegmentError e;
  e.nominal_length_m = 0.1;
  e.length_true_m = 0.1;
  e.chord_true_m = 0.1;
  e.length_odom_m = 0.1 * (1.0 - on_pct / 100.0);
  e.chord_odom_m = e.length_odom_m;
  e.on_track_m = 0.1 * on_pct / 100.0;
  e.angle_rad = std::atan(off_pct / 100.0);
  e.off_track_m = std::tan(e.angle_rad) * e.chord_true_m;
  e.angle_defined = true;
  return e;
}

ReportRun Run(double yaw_mean_deg, double coverage_pct, std::vector<double> on_pct) {
  ReportRun run;
  run.name = "pooled_line";
  run.dir = run.name + "-" + std::to_string(yaw_mean_deg);
  run.scored = true;
  run.mission_outcome = "completed";
  run.yaw_error_mean_deg = yaw_mean_deg;
  run.coverage_pct = coverage_pct;
  for (double on : on_pct) run.segments_raw.push_back(Segment(on, on / 2.0));
  run.segments_raw_physical = run.segments_raw;
  for (SegmentError& e : run.segments_raw_physical) e.on_track_m -= 0.1 * 0.01;  // 1 point less
  return run;
}

// summary.json "scenarios"[0] of two trials: on-track 1, 2, 3 % and 4, 5, 6 % at 0.1 m
nlohmann::json TwoTrialSummary() {
  const std::vector<ReportRun> runs = {Run(1.0, 90.0, {1.0, 2.0, 3.0}),
                                       Run(2.0, 100.0, {4.0, 5.0, 6.0})};
  const Report report = BuildReport(runs, {0.1, 0.5}, nullptr);
  const nlohmann::json summary = nlohmann::json::parse(ReportJson(report).dump());
  return summary["scenarios"][0];
}

ExpectBounds MinMax(double min, double max) { return {min, max, std::nullopt, std::nullopt}; }
ExpectBounds Band(double band) { return {std::nullopt, std::nullopt, band, std::nullopt}; }

int Failed(const std::vector<BandCheck>& checks) {
  int n = 0;
  for (const BandCheck& c : checks) n += c.pass ? 0 : 1;
  return n;
}

TEST(BatchExpectCheck, PooledMedianRestsOnTheSegmentsOfEveryTrial) {
  const nlohmann::json g = TwoTrialSummary();
  // six pooled segments 1..6: p50 = 3.5; each trial alone has median 2 or 5
  const std::vector<BandCheck> median =
      CheckBatchExpectBand("on_track_pct@0.1.p50", MinMax(3.4, 3.6), g);
  ASSERT_EQ(median.size(), 2u);
  EXPECT_NEAR(median[0].value, 3.5, 1e-9) << "pooled on-track p50 at 0.1 m";
  EXPECT_EQ(Failed(median), 0);
  EXPECT_EQ(median[0].metric, "pooled on_track_pct@0.1.p50");
  // rank h = 5 * 0.1 = 0.5: p10 = 1.5, p90 = 5.5 of the pool
  const std::vector<BandCheck> spread = CheckBatchExpectBand("on_track_pct@0.1", Band(5.5), g);
  ASSERT_EQ(spread.size(), 2u);
  EXPECT_NEAR(spread[0].value, 1.5, 1e-9) << "pooled on-track p10";
  EXPECT_NEAR(spread[1].value, 5.5, 1e-9) << "pooled on-track p90";
  EXPECT_EQ(Failed(spread), 0);
  EXPECT_EQ(Failed(CheckBatchExpectBand("on_track_pct@0.1", Band(5.4), g)), 1)
      << "pooled p90 5.5 is outside +-5.4";
  const std::vector<BandCheck> off = CheckBatchExpectBand("off_track_pct@0.1.p50", Band(1.7), g);
  ASSERT_EQ(off.size(), 1u);
  EXPECT_NEAR(off[0].value, 1.75, 1e-9) << "pooled off-track p50 (half the on-track errors)";
  EXPECT_FALSE(off[0].pass) << "off-track p50 1.75 passed |x| <= 1.7";
}

TEST(BatchExpectCheck, ScalarsArePooledOverTheTrials) {
  const nlohmann::json g = TwoTrialSummary();
  const std::vector<BandCheck> yaw = CheckBatchExpectBand("yaw_error_deg_mean", Band(1.4), g);
  ASSERT_EQ(yaw.size(), 1u);
  EXPECT_DOUBLE_EQ(yaw[0].value, 1.5) << "pooled yaw error mean of the per-run means 1 and 2";
  EXPECT_FALSE(yaw[0].pass) << "yaw mean 1.5 passed |x| <= 1.4";
  EXPECT_NEAR(CheckBatchExpectBand("yaw_error_deg_std", MinMax(0, 1), g)[0].value, std::sqrt(0.5),
              1e-12)
      << "sample std of the per-run means 1 and 2";
  const std::vector<BandCheck> coverage = CheckBatchExpectBand("coverage_pct", MinMax(94, 96), g);
  EXPECT_DOUBLE_EQ(coverage[0].value, 95.0) << "mean coverage of 90 and 100";
  EXPECT_EQ(Failed(coverage), 0);
  const std::vector<BandCheck> runs = CheckBatchExpectBand("runs_scored", MinMax(3, 10), g);
  ASSERT_EQ(runs.size(), 2u);
  EXPECT_DOUBLE_EQ(runs[0].value, 2.0) << "runs_scored of a two-trial pool";
  EXPECT_EQ(Failed(runs), 1) << "2 scored runs passed min 3";
  EXPECT_EQ(runs[0].metric, "pooled runs_scored");
}

TEST(BatchExpectCheck, PhysicalTruthPoolsItsOwnSegments) {
  const nlohmann::json g = TwoTrialSummary();
  const std::vector<BandCheck> median =
      CheckBatchExpectBand("physical_truth.on_track_pct@0.1.p50", MinMax(2.4, 2.6), g);
  ASSERT_EQ(median.size(), 2u);
  EXPECT_NEAR(median[0].value, 2.5, 1e-9) << "physical-truth pooled on-track p50 (one point less)";
  EXPECT_EQ(median[0].metric, "pooled physical_truth.on_track_pct@0.1.p50");
  EXPECT_EQ(Failed(median), 0);
}

TEST(BatchExpectCheck, WhatIsNotPooledIsNoBand) {
  const nlohmann::json g = TwoTrialSummary();
  // 0.5 m was asked for but no run had a segment of it
  const std::vector<BandCheck> none = CheckBatchExpectBand("on_track_pct@0.5.p50", Band(10), g);
  ASSERT_EQ(none.size(), 1u);
  EXPECT_FALSE(none[0].pass) << "a length without pooled segments passed";
  // a scenario whose trials all failed: nothing pooled, every band fails as not measured
  nlohmann::json failed = g;
  failed["n"] = 0;
  failed["yaw_error_deg"] = nullptr;
  failed["coverage_pct_mean"] = nullptr;
  for (const char* metric : {"yaw_error_deg_mean", "coverage_pct"}) {
    const std::vector<BandCheck> checks = CheckBatchExpectBand(metric, Band(100), failed);
    ASSERT_EQ(checks.size(), 1u) << metric;
    EXPECT_FALSE(checks[0].pass) << metric << " of an empty pool passed";
    EXPECT_EQ(checks[0].note, "not measured") << metric;
  }
}

TEST(BatchExpectCheck, OnlyPooledStatisticsAreNames) {
  for (const char* known : {"on_track_pct", "on_track_pct@0.1", "on_track_pct@0.5.p50",
                            "off_track_pct.p90", "physical_truth.off_track_pct@0.2.p50",
                            "yaw_error_deg_mean", "coverage_pct", "runs_scored"}) {
    EXPECT_TRUE(IsKnownBatchExpectMetric(known)) << known;
  }
  // per-run only: a mission outcome, sample counts and times are no pooled statistic
  for (const char* unknown :
       {"mission_outcome", "yaw_error_deg_n", "t_contact_s", "on_track_pct@x", "on_track_pct.p99",
        "physical_truth.coverage_pct", "physical_truth.runs_scored", "runs"}) {
    EXPECT_FALSE(IsKnownBatchExpectMetric(unknown)) << unknown;
  }
  const std::vector<BandCheck> checks =
      CheckBatchExpectBand("t_contact_s", Band(1), TwoTrialSummary());
  ASSERT_EQ(checks.size(), 1u);
  EXPECT_FALSE(checks[0].pass);
  EXPECT_EQ(checks[0].note, "unknown metric");
}

}  // namespace
}  // namespace tacsim::metrics
