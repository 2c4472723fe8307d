// Per-run metrics on synthetic logs with known errors: yaw error (Table II), body error (Fig 8),
// path lengths, the contact phase and the metrics.json layout.

#include "metrics/run_metrics.h"

#include <gtest/gtest.h>

#include "metrics/metrics_json.h"
#include "synthetic_log.h"

namespace tacsim::metrics {
namespace {

using test::kDeg;

TEST(RunMetricsTest, PerfectEstimateScoresZeroErrorsAndFullCoverage) {
  // 5.5 mm per sample, so a 0.1 m segment takes 19 samples whatever the rounding
  const std::vector<Eigen::Vector2d> truth = test::Line(1.2, 0.11);
  const std::vector<LogRow> rows = test::MakeLog(truth, truth);
  const RunMetrics m = ComputeRunMetrics(rows, PhaseTimesFromLog(rows), EeGeometry{});
  EXPECT_NEAR(m.path_length_true_m, 218 * 0.0055, 1e-9) << "path_length_true_m";
  EXPECT_NEAR(m.path_length_odom_m, 218 * 0.0055, 1e-9) << "path_length_odom_m";
  EXPECT_NEAR(m.coverage_pct, 100.0, 1e-9) << "coverage_pct";
  EXPECT_NEAR(m.yaw_error_deg.mean, 0.0, 1e-9) << "yaw_error_deg.mean";
  EXPECT_NEAR(m.tcp_error_final_m, 0.0, 1e-9) << "tcp_error_final_m";
  EXPECT_NEAR(m.body_error_rms_m, 0.0, 1e-9) << "body_error_m.rms";
  ASSERT_EQ(m.track_errors.size(), 8u) << "one summary per segment length";
  EXPECT_EQ(m.track_errors[1].length_m, 0.1);
  EXPECT_EQ(m.track_errors[1].segments, 11) << "segments of 0.1 m (19 samples) in 218 samples";
  EXPECT_NEAR(m.track_errors[1].on_track_pct.p50, 0.0, 1e-9) << "on_track_pct p50";
  EXPECT_EQ(m.track_errors[7].segments, 1) << "segments of 1 m in 1.2 m";
}

TEST(RunMetricsTest, IsolatedRotaryReadFailuresDoNotMoveTheTruth) {
  // a read failure logs theta = +14.59 deg for one row; the truth's forward kinematics must not
  // follow it (the estimate is perfect, so the path lengths and the coverage must stay exact)
  const std::vector<Eigen::Vector2d> truth = test::Line(1.2, 0.11);
  std::vector<LogRow> rows = test::MakeLog(truth, truth);
  for (size_t i = 20; i + 1 < rows.size(); i += 37) rows[i].joint_theta_rad = 14.59 * kDeg;
  const RunMetrics m = ComputeRunMetrics(rows, PhaseTimesFromLog(rows), EeGeometry{});
  EXPECT_NEAR(m.path_length_true_m, 218 * 0.0055, 1e-9) << "path_length_true_m";
  EXPECT_NEAR(m.coverage_pct, 100.0, 1e-9) << "coverage_pct";
  EXPECT_NEAR(m.track_errors[1].on_track_pct.p90, 0.0, 1e-9) << "on_track_pct p90 at 0.1 m";
}

TEST(RunMetricsTest, YawErrorIsEstimateMinusTruthMeanOverTheContactPhase) {
  // the joint reads theta but the body is aligned with the wall (theta_true = 0): the estimate
  // gamma_SB = -theta is off by -theta
  const std::vector<Eigen::Vector2d> truth = test::Line(0.5);
  test::SyntheticOptions o;
  o.theta_rad = 0.0;
  std::vector<LogRow> rows = test::MakeLog(truth, truth, o);
  for (LogRow& row : rows) {
    row.joint_theta_rad = 3.0 * kDeg;
    row.gamma_SB_est_rad = -3.0 * kDeg;
  }
  const RunMetrics m = ComputeRunMetrics(rows, PhaseTimesFromLog(rows), EeGeometry{});
  EXPECT_NEAR(m.yaw_error_deg.mean, -3.0, 1e-9) << "yaw_error_deg.mean";
  EXPECT_NEAR(m.yaw_error_deg.std, 0.0, 1e-9) << "yaw_error_deg.std";
  EXPECT_EQ(m.yaw_error_deg.count, static_cast<int>(truth.size())) << "in-contact rows";
}

TEST(RunMetricsTest, BodyErrorIsTheTcpErrorWhenTheVehicleIsAligned) {
  // estimate offset by (+1 cm, -2 cm) in x, z: eq 22 with delta theta = 0
  const std::vector<Eigen::Vector2d> truth = test::Line(0.5);
  std::vector<Eigen::Vector2d> estimate;
  for (const auto& p : truth) estimate.push_back(p + Eigen::Vector2d(0.01, -0.02));
  const std::vector<LogRow> rows = test::MakeLog(truth, estimate);
  const RunMetrics m = ComputeRunMetrics(rows, PhaseTimesFromLog(rows), EeGeometry{});
  EXPECT_NEAR(m.body_error_x_mean_m, 0.01, 1e-9) << "body_error_m.x_mean";
  EXPECT_NEAR(m.body_error_y_mean_m, 0.0, 1e-9) << "body_error_m.y_mean";
  EXPECT_NEAR(m.body_error_z_mean_m, -0.02, 1e-9) << "body_error_m.z_mean";
  EXPECT_NEAR(m.tcp_error_final_m, std::hypot(0.01, 0.02), 1e-9) << "tcp_error_final_m";
}

TEST(RunMetricsTest, WallYawDoesNotChangeTheWallFrameMetrics) {
  // eq 17 rotates the mocap truth into S: a 15 deg wall scores like a 0 deg one
  const std::vector<Eigen::Vector2d> truth = test::Line(0.8, 0.1, 30.0);
  std::vector<Eigen::Vector2d> estimate;
  for (const auto& p : truth) estimate.push_back(0.97 * p);
  test::SyntheticOptions o;
  o.wall_yaw_deg = 15.0;
  const std::vector<LogRow> rows = test::MakeLog(truth, estimate, o);
  const RunMetrics m = ComputeRunMetrics(rows, PhaseTimesFromLog(rows), EeGeometry{});
  EXPECT_NEAR(m.path_length_true_m, 0.8, 1e-9) << "path_length_true_m on a 15 deg wall";
  EXPECT_NEAR(m.track_errors[1].on_track_pct.p50, 3.0, 1e-9) << "on_track_pct p50";
  EXPECT_NEAR(m.yaw_error_deg.mean, 0.0, 1e-9) << "yaw_error_deg.mean on a 15 deg wall";
}

TEST(RunMetricsTest, ScoresOnlyThePhaseFromContactToTheEndOfThePath) {
  const std::vector<Eigen::Vector2d> truth = test::Line(1.0);
  test::SyntheticOptions o;
  o.post_contact_rows = 20;
  const std::vector<LogRow> rows = test::MakeLog(truth, truth, o);
  PhaseTimes phase = PhaseTimesFromLog(rows);
  EXPECT_EQ(phase.t_contact_us, o.t_contact_us) << "t_c = first in_contact row";
  EXPECT_EQ(phase.t_end_us, o.t_contact_us + static_cast<int64_t>(truth.size()) * o.dt_us)
      << "end = the row after the last in_contact row";
  phase.t_end_us = o.t_contact_us + 5000000;  // half way
  const RunMetrics m = ComputeRunMetrics(rows, phase, EeGeometry{});
  EXPECT_NEAR(m.path_length_true_m, 0.495, 1e-9) << "path_length_true_m of [t_c, t_end)";
  EXPECT_EQ(m.contact_rows, 100);
  EXPECT_NEAR(m.t_contact_s, 2.0, 1e-12);
}

// Motion-capture noise on the body and a 0.5 deg error of the mocap wall: the paper's truth
// (eq 17) scores a perfect estimate with errors and a longer true path; the physical truth (the
// simulated tip and wall) scores it exact.
TEST(RunMetricsTest, PhysicalTruthScoresAPerfectEstimateExactlyUnderMocapNoise) {
  const std::vector<Eigen::Vector2d> truth = test::Line(1.2, 0.11);
  test::SyntheticOptions o;
  o.wall_yaw_deg = 20.0;
  std::vector<LogRow> rows = test::MakeLog(truth, truth, o);
  uint32_t state = 12345;
  const auto noise_m = [&state] {  // +-1 mm, deterministic
    state = state * 1664525u + 1013904223u;
    return 0.002 * (static_cast<double>(state >> 8) / 16777216.0 - 0.5);
  };
  for (LogRow& row : rows) {
    row.mocap_p_WB += Eigen::Vector3d(noise_m(), noise_m(), noise_m());
    row.mocap_q_W_wall = row.mocap_q_W_wall * Eigen::Quaterniond(Rz(0.5 * kDeg));
  }
  MetricsConfig physical;
  physical.truth = TruthSource::kPhysical;
  const RunMetrics m = ComputeRunMetrics(rows, PhaseTimesFromLog(rows), EeGeometry{}, physical);
  EXPECT_NEAR(m.path_length_true_m, 218 * 0.0055, 1e-9) << "physical path_length_true_m";
  EXPECT_NEAR(m.coverage_pct, 100.0, 1e-9) << "physical coverage_pct";
  EXPECT_NEAR(m.yaw_error_deg.mean, 0.0, 1e-9) << "physical yaw_error_deg.mean";
  EXPECT_NEAR(m.tcp_error_final_m, 0.0, 1e-9) << "physical tcp_error_final_m";
  EXPECT_NEAR(m.body_error_rms_m, 0.0, 1e-9) << "physical body_error_m.rms";
  EXPECT_NEAR(m.track_errors[1].on_track_pct.p90, 0.0, 1e-9) << "physical on_track_pct p90";
  EXPECT_NEAR(m.track_errors[1].off_track_pct.p90, 0.0, 1e-9) << "physical off_track_pct p90";

  const RunMetrics mocap = ComputeRunMetrics(rows, PhaseTimesFromLog(rows), EeGeometry{});
  EXPECT_GT(mocap.path_length_true_m, m.path_length_true_m + 0.005)
      << "mocap noise lengthens the paper truth's path (path_length_true_m)";
  EXPECT_NEAR(mocap.yaw_error_deg.mean, 0.5, 1e-6) << "mocap wall 0.5 deg off (yaw_error_deg)";
  EXPECT_GT(std::abs(mocap.track_errors[1].on_track_pct.p50), 0.5)
      << "the noisy truth scores a perfect estimate with an error (on_track_pct p50)";
}

TEST(RunMetricsTest, NoContactGivesEmptyMetrics) {
  const std::vector<Eigen::Vector2d> truth = test::Line(0.3);
  std::vector<LogRow> rows = test::MakeLog(truth, truth);
  for (LogRow& row : rows) row.in_contact = false;
  const RunMetrics m = ComputeRunMetrics(rows, PhaseTimesFromLog(rows), EeGeometry{});
  EXPECT_EQ(m.t_contact_s, -1.0);
  EXPECT_EQ(m.contact_rows, 0);
  EXPECT_EQ(m.track_errors.size(), 8u) << "every length still listed";
  EXPECT_EQ(m.track_errors[0].segments, 0);
}

TEST(MetricsJsonTest, LengthKeysAreShortestDecimalsWithOneFractionDigit) {
  EXPECT_EQ(LengthKey(0.05), "0.05");
  EXPECT_EQ(LengthKey(0.1), "0.1");
  EXPECT_EQ(LengthKey(0.25), "0.25");
  EXPECT_EQ(LengthKey(0.75), "0.75");
  EXPECT_EQ(LengthKey(1.0), "1.0");
}

TEST(MetricsJsonTest, PhysicalTruthHoldsTheScoresOfTheSecondTruth) {
  const std::vector<Eigen::Vector2d> truth = test::Line(0.5);
  const std::vector<LogRow> rows = test::MakeLog(truth, truth);
  MetricsConfig physical;
  physical.truth = TruthSource::kPhysical;
  nlohmann::ordered_json j;
  AppendPhysicalTruthJson(ComputeRunMetrics(rows, PhaseTimesFromLog(rows), EeGeometry{}, physical),
                          &j);
  ASSERT_TRUE(j.contains("physical_truth"));
  for (const char* key :
       {"truth", "path_length_true_m", "coverage_pct", "yaw_error_deg", "on_track_pct",
        "off_track_pct", "tcp_error_final_m", "body_error_m", "segments"}) {
    EXPECT_TRUE(j["physical_truth"].contains(key)) << "physical_truth." << key;
  }
  EXPECT_NEAR(j["physical_truth"]["coverage_pct"].get<double>(), 100.0, 1e-9);
}

TEST(MetricsJsonTest, MetricsJsonHoldsTheDesignKeys) {
  const std::vector<Eigen::Vector2d> truth = test::Line(1.2, 0.11);
  std::vector<Eigen::Vector2d> estimate;
  for (const auto& p : truth) estimate.push_back(0.96 * p);
  const std::vector<LogRow> rows = test::MakeLog(truth, estimate);
  const MetricsConfig config;
  const RunMetrics m = ComputeRunMetrics(rows, PhaseTimesFromLog(rows), EeGeometry{}, config);
  nlohmann::ordered_json j;
  AppendRunMetricsJson(m, config, &j);
  for (const char* key :
       {"t_contact_s", "t_aligned_s", "path_length_true_m", "path_length_odom_m", "coverage_pct",
        "yaw_error_deg", "on_track_pct", "off_track_pct", "tcp_error_final_m", "body_error_m",
        "segments", "coverage_sensitivity_pct", "metrics_config"}) {
    EXPECT_TRUE(j.contains(key)) << "metrics.json key " << key;
  }
  for (const char* l : {"0.05", "0.1", "0.2", "0.25", "0.3", "0.5", "0.75", "1.0"}) {
    ASSERT_TRUE(j["on_track_pct"].contains(l)) << "on_track_pct." << l;
    ASSERT_TRUE(j["off_track_pct"].contains(l)) << "off_track_pct." << l;
    for (const char* p : {"p10", "p25", "p50", "p75", "p90", "n", "outliers"}) {
      EXPECT_TRUE(j["on_track_pct"][l].contains(p)) << "on_track_pct." << l << "." << p;
    }
    EXPECT_NEAR(j["on_track_pct"][l]["p50"].get<double>(), 4.0, 1e-9)
        << "on_track_pct." << l << ".p50 of a 0.96 estimate";
  }
  EXPECT_EQ(j["segments"]["0.1"].get<int>(), 11) << "segments.0.1";
  EXPECT_TRUE(j["coverage_sensitivity_pct"].contains("min_ratio_0.25"));
  EXPECT_TRUE(j["coverage_sensitivity_pct"].contains("min_ratio_0.75"));
  for (const char* key : {"mean", "min", "max", "std"}) {
    EXPECT_TRUE(j["yaw_error_deg"].contains(key)) << "yaw_error_deg." << key;
  }
}

}  // namespace
}  // namespace tacsim::metrics
