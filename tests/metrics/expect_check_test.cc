// Unit: `expect:` bands evaluated on a metrics.json: scalars, the on/off-track distributions per
// segment length, percentiles, min_length_m, and what is not measured.
#include "metrics/expect_check.h"

#include <gtest/gtest.h>

#include <cmath>

namespace tacsim::metrics {
namespace {

nlohmann::json Metrics() {
  return nlohmann::json::parse(R"({
    "status": "ok", "coverage_pct": 93.5,
    "yaw_error_deg": {"mean": -1.5, "min": -3.0, "max": 0.5, "std": 0.7, "n": 100},
    "tcp_error_final_m": 0.02,
    "on_track_pct": {
      "0.05": {"n": 20, "p10": -9.0, "p25": -1, "p50": 0.5, "p75": 2, "p90": 9.0},
      "0.1": {"n": 10, "p10": -2.0, "p25": -1, "p50": 1.0, "p75": 2, "p90": 4.0},
      "0.5": {"n": 2, "p10": 1.0, "p25": 1, "p50": 2.0, "p75": 3, "p90": 6.0},
      "1.0": {"n": 0, "p10": null, "p25": null, "p50": null, "p75": null, "p90": null}},
    "off_track_pct": {"0.1": {"n": 10, "p10": -1.0, "p25": 0, "p50": 0.2, "p75": 1, "p90": 1.5}}
  })");
}

int Failed(const std::vector<BandCheck>& checks) {
  int n = 0;
  for (const BandCheck& c : checks) n += c.pass ? 0 : 1;
  return n;
}

TEST(ExpectCheck, MissionOutcomeMustBeCompletedUnlessTheBandNamesIt) {
  nlohmann::json m = Metrics();
  EXPECT_FALSE(CheckMissionOutcome(m).has_value()) << "a metrics.json without mission_outcome";
  m["mission_outcome"] = "recovery_failed";
  const std::optional<BandCheck> implicit = CheckMissionOutcome(m);
  ASSERT_TRUE(implicit.has_value());
  EXPECT_FALSE(implicit->pass) << "recovery_failed passed the implicit completed check";
  EXPECT_EQ(implicit->note, "recovery_failed");
  EXPECT_EQ(implicit->bound, "== completed");
  const auto named = CheckExpectBand("mission_outcome", {}, m, "recovery_failed");
  ASSERT_EQ(named.size(), 1u);
  EXPECT_TRUE(named[0].pass) << "the outcome the band names";
  EXPECT_EQ(Failed(CheckExpectBand("mission_outcome", {}, m, "completed")), 1);
  EXPECT_TRUE(IsKnownExpectMetric("mission_outcome"));
  m["mission_outcome"] = "completed";
  EXPECT_TRUE(CheckMissionOutcome(m)->pass);
}

TEST(ExpectCheck, PhysicalTruthPrefixChecksTheSecondTruth) {
  nlohmann::json m = Metrics();
  // the noisy mocap truth says 93.5 %; the simulation's contact-point truth says 99 %
  m["physical_truth"] = Metrics();
  m["physical_truth"]["coverage_pct"] = 99.0;
  m["physical_truth"]["on_track_pct"]["0.1"]["p90"] = 1.0;
  EXPECT_TRUE(IsKnownExpectMetric("physical_truth.coverage_pct"));
  EXPECT_TRUE(IsKnownExpectMetric("physical_truth.on_track_pct@0.1.p90"));
  EXPECT_FALSE(IsKnownExpectMetric("physical_truth.t_contact_s"))
      << "t_contact_s has no second truth";
  EXPECT_FALSE(IsKnownExpectMetric("physical_truth.mission_outcome"));
  const auto coverage = CheckExpectBand("physical_truth.coverage_pct", {95.0, {}, {}, {}}, m);
  ASSERT_EQ(coverage.size(), 1u);
  EXPECT_TRUE(coverage[0].pass) << "99 >= 95 on the physical truth";
  EXPECT_EQ(coverage[0].metric, "physical_truth.coverage_pct") << "the label names the truth";
  EXPECT_EQ(Failed(CheckExpectBand("coverage_pct", {95.0, {}, {}, {}}, m)), 1)
      << "the paper truth's 93.5 stays what it is";
  const auto p90 = CheckExpectBand("physical_truth.on_track_pct@0.1.p90", {{}, 2.0, {}, {}}, m);
  ASSERT_EQ(p90.size(), 1u);
  EXPECT_TRUE(p90[0].pass) << "1.0 <= 2";
  EXPECT_EQ(p90[0].metric, "physical_truth.on_track_pct@0.1.p90");
  m.erase("physical_truth");
  const auto missing = CheckExpectBand("physical_truth.coverage_pct", {95.0, {}, {}, {}}, m);
  ASSERT_EQ(missing.size(), 1u);
  EXPECT_FALSE(missing[0].pass) << "no physical_truth must not pass";
  EXPECT_NE(missing[0].note.find("no physical_truth"), std::string::npos) << missing[0].note;
}

TEST(ExpectCheck, ScalarMinMaxAndSymmetricBand) {
  const nlohmann::json m = Metrics();
  EXPECT_EQ(Failed(CheckExpectBand("coverage_pct", {90.0, {}, {}, {}}, m)), 0) << "93.5 >= 90";
  const auto low = CheckExpectBand("coverage_pct", {95.0, {}, {}, {}}, m);
  ASSERT_EQ(low.size(), 1u);
  EXPECT_FALSE(low[0].pass) << "93.5 < 95";
  EXPECT_DOUBLE_EQ(low[0].value, 93.5) << "the measured value is reported";
  EXPECT_EQ(Failed(CheckExpectBand("yaw_error_deg_mean", {{}, {}, 1.0, {}}, m)), 1) << "|-1.5| > 1";
  EXPECT_EQ(Failed(CheckExpectBand("yaw_error_deg_mean", {{}, {}, 2.0, {}}, m)), 0);
  EXPECT_EQ(Failed(CheckExpectBand("yaw_error_deg_min", {-4.0, -2.0, {}, {}}, m)), 0)
      << "-4 <= -3 <= -2";
  // yaw_error_deg_n: the in-contact rows (sample_drop's band)
  EXPECT_EQ(Failed(CheckExpectBand("yaw_error_deg_n", {90.0, 99.0, {}, {}}, m)), 1)
      << "yaw_error_deg_n 100 > 99";
  EXPECT_EQ(Failed(CheckExpectBand("yaw_error_deg_n", {90.0, 100.0, {}, {}}, m)), 0)
      << "yaw_error_deg_n 90 <= 100 <= 100";
}

TEST(ExpectCheck, DistributionBandChecksP10AndP90AtEveryMeasuredLength) {
  const auto checks = CheckExpectBand("on_track_pct", {{}, {}, 5.0, {}}, Metrics());
  // 0.05, 0.1 and 0.5 have segments (1.0 has none): p10 and p90 each
  ASSERT_EQ(checks.size(), 6u);
  EXPECT_EQ(Failed(checks), 3) << "0.05 p10 -9, 0.05 p90 9 and 0.5 p90 6 are outside +-5";
  EXPECT_EQ(checks[0].metric, "on_track_pct@0.05.p10");
}

TEST(ExpectCheck, MinLengthSkipsTheShortSegments) {
  const auto checks = CheckExpectBand("on_track_pct", {{}, {}, 5.0, 0.1}, Metrics());
  ASSERT_EQ(checks.size(), 4u) << "0.1 and 0.5 only";
  EXPECT_EQ(Failed(checks), 1) << "0.5 p90 6 > 5";
}

TEST(ExpectCheck, OneLengthAndOnePercentile) {
  const nlohmann::json m = Metrics();
  EXPECT_EQ(Failed(CheckExpectBand("on_track_pct@0.1", {{}, {}, 5.0, {}}, m)), 0);
  EXPECT_EQ(Failed(CheckExpectBand("on_track_pct@0.10", {{}, {}, 3.0, {}}, m)), 1)
      << "0.10 names the 0.1 length; p90 4 > 3";
  const auto p50 = CheckExpectBand("on_track_pct@0.5.p50", {1.5, {}, {}, {}}, m);
  ASSERT_EQ(p50.size(), 1u);
  EXPECT_TRUE(p50[0].pass) << "p50 2 >= 1.5";
  EXPECT_EQ(Failed(CheckExpectBand("off_track_pct.p50", {{}, 0.1, {}, {}}, m)), 1)
      << "p50 0.2 > 0.1 at the one length";
}

TEST(ExpectCheck, WhatIsNotMeasuredFails) {
  const nlohmann::json m = Metrics();
  const auto none = CheckExpectBand("on_track_pct@1.0", {{}, {}, 5.0, {}}, m);
  ASSERT_EQ(none.size(), 1u);
  EXPECT_FALSE(none[0].pass) << "no segments of 1 m";
  nlohmann::json no_contact = m;
  no_contact["yaw_error_deg"] = nullptr;
  const auto yaw = CheckExpectBand("yaw_error_deg_mean", {{}, {}, 5.0, {}}, no_contact);
  ASSERT_EQ(yaw.size(), 1u);
  EXPECT_FALSE(yaw[0].pass) << "a null metric is not a pass";
  EXPECT_TRUE(std::isnan(yaw[0].value));
}

TEST(ExpectCheck, KnowsItsMetricNames) {
  EXPECT_TRUE(IsKnownExpectMetric("coverage_pct"));
  EXPECT_TRUE(IsKnownExpectMetric("on_track_pct@0.25.p90"));
  EXPECT_TRUE(IsKnownExpectMetric("off_track_pct.p10"));
  EXPECT_FALSE(IsKnownExpectMetric("coverage"));
  EXPECT_FALSE(IsKnownExpectMetric("on_track_pct@abc"));
  EXPECT_FALSE(IsKnownExpectMetric("on_track_pct.p99"));
  EXPECT_FALSE(CheckExpectBand("coverage", {1.0, {}, {}, {}}, Metrics())[0].pass);
}

}  // namespace
}  // namespace tacsim::metrics
