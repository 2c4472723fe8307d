// The batch report tables: N, yaw-error statistics across runs, mean coverage, the paper's
// Table II values beside ours, and the runs that are not scored.

#include "metrics/report.h"

#include <gtest/gtest.h>

namespace tacsim::metrics {
namespace {

ReportRun MakeRun(const std::string& name, const std::string& set, double yaw, double coverage) {
  ReportRun run;
  run.dir = name + "-" + std::to_string(yaw);
  run.name = name;
  run.paper_set = set;
  run.scored = true;
  run.yaw_error_mean_deg = yaw;
  run.coverage_pct = coverage;
  SegmentError e;
  e.nominal_length_m = 0.1;
  e.length_true_m = 0.1;
  e.length_odom_m = 0.1 - yaw * 1e-3;
  e.on_track_m = yaw * 1e-3;
  e.angle_defined = true;
  run.segments_raw = {e};
  return run;
}

TEST(ReportTest, TwoRunsGiveTheRightNAndMeans) {
  std::vector<ReportRun> runs = {MakeRun("set2_line_0deg", "set2", 2.0, 90.0),
                                 MakeRun("set2_line_0deg", "set2", 4.0, 100.0)};
  ReportRun failed = MakeRun("set2_line_0deg", "set2", 50.0, 0.0);
  failed.scored = false;
  failed.failure = "status failed (crashed into the floor)";
  runs.push_back(failed);
  const Report report = BuildReport(runs, {0.1, 0.25}, nullptr);
  ASSERT_EQ(report.scenarios.size(), 1u);
  const GroupSummary& g = report.scenarios[0];
  EXPECT_EQ(g.runs, 3);
  EXPECT_EQ(g.n, 2) << "N counts the scored runs";
  EXPECT_DOUBLE_EQ(g.yaw_error_deg.mean, 3.0) << "yaw error mean of the per-run means";
  EXPECT_DOUBLE_EQ(g.yaw_error_deg.min, 2.0);
  EXPECT_DOUBLE_EQ(g.yaw_error_deg.max, 4.0);
  EXPECT_NEAR(g.yaw_error_deg.std, std::sqrt(2.0), 1e-15) << "sample std of 2 and 4";
  EXPECT_DOUBLE_EQ(g.coverage_mean_pct, 95.0) << "mean coverage";
  ASSERT_EQ(g.failed.size(), 1u);
  EXPECT_NE(g.failed[0].find("crashed"), std::string::npos);
  ASSERT_NE(g.paper, nullptr);
  EXPECT_EQ(g.paper->n, 8) << "paper set 2 N";
  EXPECT_DOUBLE_EQ(g.paper->yaw_mean_deg, 2.8);
  EXPECT_DOUBLE_EQ(g.paper->coverage_pct, 100.0);
  EXPECT_EQ(g.raw[0].segments, 2) << "segments pooled over the runs";
  EXPECT_NEAR(g.raw[0].on_track_pct.p50, 3.0, 1e-9) << "pooled on-track median";
  EXPECT_EQ(g.raw[1].segments, 0);
  EXPECT_EQ(report.total.paper, nullptr) << "no paper total for one set";

  const nlohmann::ordered_json j = ReportJson(report);
  EXPECT_EQ(j["scenarios"][0]["n"].get<int>(), 2);
  EXPECT_DOUBLE_EQ(j["scenarios"][0]["yaw_error_deg"]["mean"].get<double>(), 3.0);
  EXPECT_DOUBLE_EQ(j["scenarios"][0]["paper"]["yaw_error_deg"]["mean"].get<double>(), 2.8);
  EXPECT_TRUE(j["scenarios"][0]["on_track_pct"]["raw"].contains("0.1"));
  const std::string md = ReportMarkdown(report);
  EXPECT_NE(md.find("| set2_line_0deg | set2 | 2 | 3.00 | 2.00 | 4.00 | 1.41 | 95.0 | 8 | 2.8"),
            std::string::npos)
      << md;
  const std::string csv = ReportCsv(report);
  EXPECT_NE(csv.find("set2_line_0deg,set2,3,2,1,3.0000,2.0000,4.0000,1.4142,95.0000,8,2.8000"),
            std::string::npos)
      << csv;
}

TEST(ReportTest, PhysicalTruthVariantPoolsItsOwnSegments) {
  std::vector<ReportRun> runs = {MakeRun("set2_line_0deg", "set2", 2.0, 90.0),
                                 MakeRun("set2_line_0deg", "set2", 4.0, 100.0)};
  // against the contact-point truth the same estimates are 1 point better
  for (ReportRun& run : runs) {
    run.segments_raw_physical = run.segments_raw;
    run.segments_raw_physical[0].on_track_m -= 1e-3;
  }
  const Report report = BuildReport(runs, {0.1}, nullptr);
  const GroupSummary& g = report.scenarios[0];
  ASSERT_EQ(g.raw_physical.size(), 1u);
  EXPECT_EQ(g.raw_physical[0].segments, 2) << "physical-truth segments pooled over the runs";
  EXPECT_NEAR(g.raw_physical[0].on_track_pct.p50, 2.0, 1e-9) << "physical on-track median";
  EXPECT_NEAR(g.raw[0].on_track_pct.p50, 3.0, 1e-9) << "the mocap-truth variant is unchanged";
  const nlohmann::ordered_json j = ReportJson(report);
  EXPECT_EQ(j["scenarios"][0]["on_track_pct"]["raw_physical_truth"]["0.1"]["n"].get<int>(), 2);
  EXPECT_NE(ReportMarkdown(report).find("| 0.1 | raw, physical truth | 2 |"), std::string::npos);
  EXPECT_NE(
      TrackErrorsCsv(report).find("set2_line_0deg,raw_physical_truth,on_track_pct,0.1,2,1.2000"),
      std::string::npos)
      << TrackErrorsCsv(report);
}

TEST(ReportTest, CalibratedPhysicalTruthVariantOnlyWithItsFit) {
  std::vector<ReportRun> runs = {MakeRun("set2_line_0deg", "set2", 2.0, 90.0),
                                 MakeRun("set2_line_0deg", "set2", 4.0, 100.0)};
  for (ReportRun& run : runs) {
    run.segments_calibrated = run.segments_raw;
    run.segments_calibrated_physical = run.segments_raw;
    run.segments_calibrated_physical[0].on_track_m -= 2e-3;  // 2 points better than mocap
  }
  CalibrationResult fit, physical;
  physical.k_scale = 1.05;
  physical.segments = 2;
  const Report without = BuildReport(runs, {0.1}, &fit, &fit);
  EXPECT_TRUE(without.scenarios[0].calibrated_physical.empty())
      << "no physical-truth fit given: no calibrated physical-truth summary";
  EXPECT_TRUE(ReportJson(without)["calibration_physical_truth"].is_null());
  EXPECT_TRUE(
      ReportJson(without)["scenarios"][0]["on_track_pct"]["calibrated_physical_truth"].is_null());
  EXPECT_EQ(ReportMarkdown(without).find("calibrated, physical truth"), std::string::npos);

  const Report with = BuildReport(runs, {0.1}, &fit, &fit, &physical);
  const GroupSummary& g = with.scenarios[0];
  ASSERT_EQ(g.calibrated_physical.size(), 1u);
  EXPECT_NEAR(g.calibrated_physical[0].on_track_pct.p50, 1.0, 1e-9)
      << "calibrated physical-truth on-track median pooled over the runs";
  EXPECT_NEAR(g.calibrated[0].on_track_pct.p50, 3.0, 1e-9) << "the mocap calibrated variant";
  const nlohmann::ordered_json j = ReportJson(with);
  EXPECT_DOUBLE_EQ(j["calibration_physical_truth"]["k_scale"].get<double>(), 1.05);
  EXPECT_EQ(j["total"]["on_track_pct"]["calibrated_physical_truth"]["0.1"]["n"].get<int>(), 2);
  const std::string md = ReportMarkdown(with);
  EXPECT_NE(md.find("| 0.1 | calibrated, physical truth | 2 |"), std::string::npos) << md;
  EXPECT_NE(md.find("k_scale 1.05000"), std::string::npos) << "the fit is named in summary.md";
  EXPECT_NE(TrackErrorsCsv(with).find(
                "set2_line_0deg,calibrated_physical_truth,on_track_pct,0.1,2,0.2000"),
            std::string::npos)
      << TrackErrorsCsv(with);
}

TEST(ReportTest, TotalRowPoolsEveryScenarioAndGetsThePaperTotalWithAllFiveSets) {
  std::vector<ReportRun> runs;
  for (int set = 1; set <= 5; ++set) {
    runs.push_back(
        MakeRun("s" + std::to_string(set), "set" + std::to_string(set), set, 80.0 + set));
  }
  const Report report = BuildReport(runs, {0.1}, nullptr);
  EXPECT_EQ(report.scenarios.size(), 5u);
  EXPECT_EQ(report.total.n, 5);
  EXPECT_DOUBLE_EQ(report.total.yaw_error_deg.mean, 3.0);
  EXPECT_DOUBLE_EQ(report.total.coverage_mean_pct, 83.0);
  ASSERT_NE(report.total.paper, nullptr);
  EXPECT_EQ(report.total.paper->n, 32);
  EXPECT_DOUBLE_EQ(report.total.paper->coverage_pct, 90.0);
}

TEST(ReportTest, PaperTableIIMatchesThePaper) {
  // Table II cross-check (the paper's Table II): the N-weighted mean of the set means is 2.92 deg
  // and of the set coverages 90.04 %
  double yaw = 0.0, coverage = 0.0;
  int n = 0;
  for (const PaperSetRow& row : PaperTableII()) {
    if (row.set == "total") continue;
    yaw += row.n * row.yaw_mean_deg;
    coverage += row.n * row.coverage_pct;
    n += row.n;
  }
  EXPECT_EQ(n, 32);
  EXPECT_NEAR(yaw / n, 2.92, 0.01);
  EXPECT_NEAR(coverage / n, 90.04, 0.01);
  EXPECT_EQ(FindPaperSet("set6"), nullptr);
}

}  // namespace
}  // namespace tacsim::metrics
