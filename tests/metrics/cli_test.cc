// Integration: the tacsim binary on a short line mission (tests/metrics/data/metrics_line.yaml).
// `replay` of a run's own log reproduces its estimate bit-for-bit and its metrics.json values,
// `calibrate --json` prints absolute values independent of the run's own estimator parameters,
// `report` on two runs gives the right N and means, and bad input exits 2 naming the file.

#include <gtest/gtest.h>

#include <cmath>
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <nlohmann/json.hpp>
#include <sstream>

#include "flight_layout_csv.h"
#include "metrics/flight_bag_export.h"
#include "metrics/replay.h"
#include "metrics/run_log.h"

namespace tacsim::metrics {
namespace {
namespace fs = std::filesystem;

const std::string kTacsim = TACSIM_BINARY;
const std::string kScenario =
    std::string(TACSIM_SOURCE_DIR) + "/tests/metrics/data/metrics_line.yaml";
const std::string kOutRoot = TACSIM_TEST_OUT;

struct Result {
  int status = -1;
  std::string out;  ///< stdout and stderr
};

Result Tacsim(const std::string& args) {
  const std::string command = kTacsim + " " + args + " 2>&1";
  Result result;
  FILE* pipe = popen(command.c_str(), "r");
  if (pipe == nullptr) return result;
  char buffer[4096];
  size_t n = 0;
  while ((n = fread(buffer, 1, sizeof(buffer), pipe)) > 0) result.out.append(buffer, n);
  const int status = pclose(pipe);
  result.status = WIFEXITED(status) ? WEXITSTATUS(status) : -1;
  return result;
}

nlohmann::json ReadJson(const std::string& path) {
  std::ifstream in(path);
  EXPECT_TRUE(in.good()) << "cannot open " << path;
  return nlohmann::json::parse(in);
}

class CliTest : public ::testing::Test {
 protected:
  // two runs of one scenario (different take-off headings) in a batch folder, and run 1 again
  // flown with another k_scale (same physics: the odometry is not in the loop); one output
  // folder per test case, since ctest runs every case in its own process, maybe in parallel
  void SetUp() override {
    kOut = kOutRoot + "/" + ::testing::UnitTest::GetInstance()->current_test_info()->name();
    fs::remove_all(kOut);
    fs::create_directories(kOut + "/batch");
    const Result runs[] = {
        Tacsim("run " + kScenario + " --out " + kOut + "/batch/run1"),
        Tacsim("run " + kScenario + " --seed 2 --set randomize.initial_yaw_deg=6 --out " + kOut +
               "/batch/run2"),
        Tacsim("run " + kScenario + " --set estimator.k_scale=1.1 --out " + kOut +
               "/kscaled/run1k")};
    for (const Result& r : runs) ASSERT_EQ(r.status, 0) << "tacsim run of " << kScenario << r.out;
  }
  std::string kOut;
};

TEST_F(CliTest, ReplayOfARunsOwnLogReproducesItsEstimateAndMetrics) {
  const std::string run = kOut + "/batch/run1";
  const Result r =
      Tacsim("replay " + run + "/log.csv --out " + kOut + "/replay --force --check-identical");
  ASSERT_EQ(r.status, 0) << r.out;
  EXPECT_NE(r.out.find("bit-for-bit"), std::string::npos) << r.out;
  const std::vector<LogRow> flown = ReadLogCsv(run + "/log.csv");
  const std::vector<LogRow> replayed = ReadLogCsv(kOut + "/replay/log.csv");
  EXPECT_EQ(CountEstimateDifferences(flown, replayed), 0) << "est_* columns of the replay";
  const nlohmann::json a = ReadJson(run + "/metrics.json");
  const nlohmann::json b = ReadJson(kOut + "/replay/metrics.json");
  for (const char* key :
       {"t_contact_s", "t_aligned_s", "path_length_true_m", "path_length_odom_m", "coverage_pct",
        "yaw_error_deg", "on_track_pct", "off_track_pct", "segments", "tcp_error_final_m",
        "body_error_m", "coverage_sensitivity_pct"}) {
    EXPECT_EQ(a[key], b[key]) << "metrics.json " << key << " of the replay";
  }
  EXPECT_TRUE(b["replay"]["estimate_identical"].get<bool>());
  for (const char* f : {"tcp_true.tum", "tcp_est.tum", "body_true.tum", "body_est.tum",
                        "scenario.yaml", "events.csv"}) {
    EXPECT_TRUE(fs::exists(kOut + "/replay/" + f)) << "replay writes " << f;
  }
  std::ifstream t1(run + "/tcp_est.tum"), t2(kOut + "/replay/tcp_est.tum");
  std::stringstream s1, s2;
  s1 << t1.rdbuf();
  s2 << t2.rdbuf();
  EXPECT_EQ(s1.str(), s2.str()) << "tcp_est.tum of the replay";
}

// the dual-ball fusion replays from the logged X19 and X13 counts bit for bit
TEST_F(CliTest, ReplayOfADualBallRunReproducesItsFusionAndSlipScore) {
  const std::string run = kOut + "/dual_ball";
  ASSERT_EQ(Tacsim("run " + std::string(TACSIM_SOURCE_DIR) +
                   "/scenarios/faults/slip_dual_ball.yaml --out " + run + " --force")
                .status,
            0)
      << "tacsim run of slip_dual_ball.yaml";
  const Result r =
      Tacsim("replay " + run + "/log.csv --out " + kOut + "/dual_replay --force --check-identical");
  ASSERT_EQ(r.status, 0) << r.out;
  const nlohmann::json a = ReadJson(run + "/metrics.json");
  const nlohmann::json b = ReadJson(kOut + "/dual_replay/metrics.json");
  ASSERT_TRUE(a.contains("slip_detection")) << "slip_detection of a dual_ball run";
  EXPECT_EQ(a["slip_detection"], b["slip_detection"]) << "slip_detection of the replay";
  EXPECT_GT(a["slip_detection"]["true_positive"].get<int>(), 20) << "flagged slipping samples";
  // the same log with the paper estimator: no slip key, the X19's short odometry
  const Result paper = Tacsim("replay " + run + "/log.csv --out " + kOut +
                              "/dual_replay_paper --force --set estimator.fusion=none");
  ASSERT_EQ(paper.status, 0) << paper.out;
  const nlohmann::json c = ReadJson(kOut + "/dual_replay_paper/metrics.json");
  EXPECT_FALSE(c.contains("slip_detection")) << "fusion none writes no slip_detection";
  EXPECT_LT(c["path_length_odom_m"].get<double>(), 0.8 * a["path_length_odom_m"].get<double>())
      << "paper odometry of the slipping flight against the fused one";
}

TEST_F(CliTest, ReplayFromTheInContactColumnAloneAlsoReproducesTheEstimate) {
  const Result r = Tacsim("replay " + kOut + "/batch/run1/log.csv --out " + kOut +
                          "/replay_noevents --force --no-events --check-identical");
  EXPECT_EQ(r.status, 0) << r.out;
}

TEST_F(CliTest, ReplayWithAnotherScaleScalesTheOdometryPath) {
  const Result r = Tacsim("replay " + kOut + "/batch/run1/log.csv --out " + kOut +
                          "/replay_k --force --set estimator.k_scale=1.25 --check-identical");
  EXPECT_EQ(r.status, 1) << "--check-identical fails for other parameters: " << r.out;
  const double a = ReadJson(kOut + "/batch/run1/metrics.json")["path_length_odom_m"];
  const double b = ReadJson(kOut + "/replay_k/metrics.json")["path_length_odom_m"];
  EXPECT_NEAR(b, 1.25 * a, 1e-9 * a) << "path_length_odom_m scales with k_scale";
}

TEST_F(CliTest, CalibrateJsonPrintsAbsoluteValues) {
  const Result a = Tacsim("calibrate " + kOut + "/batch/run1 --json");
  const Result b = Tacsim("calibrate " + kOut + "/kscaled/run1k --json");
  ASSERT_EQ(a.status, 0) << a.out;
  ASSERT_EQ(b.status, 0) << b.out;
  // the JSON object is the last line (warnings go before it)
  const auto last_line = [](const std::string& text) {
    const size_t end = text.find_last_not_of('\n');
    const size_t start = text.rfind('\n', end);
    return text.substr(start == std::string::npos ? 0 : start + 1, end + 1);
  };
  const nlohmann::json ja = nlohmann::json::parse(last_line(a.out));
  const nlohmann::json jb = nlohmann::json::parse(last_line(b.out));
  ASSERT_TRUE(ja["k_scale"].is_number()) << a.out;
  ASSERT_TRUE(ja["phi_offset_deg"].is_number()) << a.out;
  EXPECT_EQ(ja.size(), 2u) << "only k_scale and phi_offset_deg";
  EXPECT_NEAR(ja["k_scale"].get<double>(), jb["k_scale"].get<double>(), 1e-6)
      << "k_scale fit does not depend on the k_scale the run flew with";
  EXPECT_NEAR(ja["phi_offset_deg"].get<double>(), jb["phi_offset_deg"].get<double>(), 1e-4);
  const Result batch = Tacsim("calibrate " + kOut + "/batch");
  EXPECT_EQ(batch.status, 0) << batch.out;
  EXPECT_NE(batch.out.find("2 runs"), std::string::npos) << batch.out;
}

TEST_F(CliTest, CalibrateAgainstThePhysicalTruthNeedsSimulatedRuns) {
  const Result r = Tacsim("calibrate " + kOut + "/batch --truth physical");
  ASSERT_EQ(r.status, 0) << r.out;
  EXPECT_NE(r.out.find("against the contact-point truth"), std::string::npos) << r.out;
  const Result report = Tacsim("report " + kOut + "/batch --no-plots");
  ASSERT_EQ(report.status, 0) << report.out;
  const nlohmann::json summary = ReadJson(kOut + "/batch/summary.json");
  ASSERT_TRUE(summary["calibration_physical_truth"].is_object())
      << "the report fits against the contact-point truth of simulated runs";
  EXPECT_GT(summary["calibration_physical_truth"]["segments"].get<int>(), 0);
  EXPECT_TRUE(summary["total"]["on_track_pct"]["calibrated_physical_truth"].contains("0.1"));
  // a run folder without the simulation's truth (as a replay of an external log writes it)
  const std::string external = kOut + "/external/run1";
  fs::create_directories(external);
  fs::copy(kOut + "/batch/run1", external, fs::copy_options::recursive);
  nlohmann::json metrics = ReadJson(external + "/metrics.json");
  metrics.erase("physical_truth");
  std::ofstream(external + "/metrics.json") << metrics.dump(2);
  const Result bad = Tacsim("calibrate " + external + " --truth physical");
  EXPECT_EQ(bad.status, 2) << bad.out;
  EXPECT_NE(bad.out.find(external + "/metrics.json: no physical_truth"), std::string::npos)
      << bad.out;
  EXPECT_EQ(Tacsim("report " + kOut + "/external --no-plots").status, 0);
  const nlohmann::json external_summary = ReadJson(kOut + "/external/summary.json");
  EXPECT_TRUE(external_summary["calibration_physical_truth"].is_null())
      << "no physical-truth fit without the simulation's truth";
  EXPECT_EQ(external_summary["total"]["on_track_pct"]["raw_physical_truth"]["0.1"]["n"].get<int>(),
            0)
      << "no raw physical-truth segments without the simulation's truth";
  EXPECT_GT(summary["total"]["on_track_pct"]["raw_physical_truth"]["0.1"]["n"].get<int>(), 0)
      << "raw physical-truth segments of the simulated runs";
}

TEST_F(CliTest, ReportOnTwoRunsGivesTheRightNAndMeans) {
  const std::string batch = kOut + "/batch";
  const Result r = Tacsim("report " + batch);
  ASSERT_EQ(r.status, 0) << r.out;
  for (const char* f : {"summary.md", "summary.csv", "summary.json", "summary_track_errors.csv",
                        "plots/data/fig6_segments.csv", "plots/data/fig7_stations.csv",
                        "plots/data/fig8_body_error.csv", "plots/data/fig9_yaw.csv",
                        "plots/data/fig10_top_view.csv", "plots/data/feedback_paths.csv"}) {
    EXPECT_TRUE(fs::exists(batch + "/" + f)) << "report writes " << f;
  }
  const double yaw1 = ReadJson(batch + "/run1/metrics.json")["yaw_error_deg"]["mean"];
  const double yaw2 = ReadJson(batch + "/run2/metrics.json")["yaw_error_deg"]["mean"];
  const double cov1 = ReadJson(batch + "/run1/metrics.json")["coverage_pct"];
  const double cov2 = ReadJson(batch + "/run2/metrics.json")["coverage_pct"];
  const nlohmann::json s = ReadJson(batch + "/summary.json");
  ASSERT_EQ(s["scenarios"].size(), 1u) << "one scenario";
  const nlohmann::json& g = s["scenarios"][0];
  EXPECT_EQ(g["name"], "metrics_line");
  EXPECT_EQ(g["n"].get<int>(), 2) << "N";
  EXPECT_NEAR(g["yaw_error_deg"]["mean"].get<double>(), 0.5 * (yaw1 + yaw2), 1e-12)
      << "yaw error mean across runs";
  EXPECT_NEAR(g["yaw_error_deg"]["min"].get<double>(), std::min(yaw1, yaw2), 1e-12);
  EXPECT_NEAR(g["yaw_error_deg"]["max"].get<double>(), std::max(yaw1, yaw2), 1e-12);
  EXPECT_NEAR(g["yaw_error_deg"]["std"].get<double>(), std::abs(yaw1 - yaw2) / std::sqrt(2.0),
              1e-12)
      << "sample std of two values";
  EXPECT_NEAR(g["coverage_pct_mean"].get<double>(), 0.5 * (cov1 + cov2), 1e-12) << "mean coverage";
  EXPECT_TRUE(g["on_track_pct"]["raw"].contains("0.1"));
  EXPECT_EQ(s["total"]["n"].get<int>(), 2);
  // the plots need Debian's matplotlib; when it is there every figure is drawn
  if (r.out.find("plots skipped") == std::string::npos) {
    for (const char* f : {"fig6_track_errors.png", "fig7_wall_paths.png", "fig8_body_error.png",
                          "fig9_yaw.png", "fig10_top_view.png", "feedback_paths.png"}) {
      EXPECT_TRUE(fs::exists(batch + "/plots/" + f)) << "report draws " << f << "\n" << r.out;
    }
  }
}

TEST_F(CliTest, ReportWithoutPythonStillWritesTheTables) {
  const Result r = Tacsim("report " + kOut + "/batch/run1 --out " + kOut +
                          "/report_nopython --python /nonexistent/python3");
  EXPECT_EQ(r.status, 0) << r.out;
  EXPECT_NE(r.out.find("plots skipped"), std::string::npos) << r.out;
  EXPECT_TRUE(fs::exists(kOut + "/report_nopython/summary.md"));
  EXPECT_EQ(ReadJson(kOut + "/report_nopython/summary.json")["scenarios"][0]["n"].get<int>(), 1)
      << "a run folder alone is a batch of one";
}

std::string FileText(const std::string& path) {
  std::ifstream in(path, std::ios::binary);
  std::ostringstream text;
  text << in.rdbuf();
  return text.str();
}

// a run's log as the authors' bag and as the real-flight CSV (the established path): `tacsim
// replay` of the bag writes the CSV replay's log.csv, TUM files and metrics, and reproduces the
// run's own estimate within rounding (the EE attitude goes through a quaternion)
TEST_F(CliTest, ReplayOfAFlightBagEqualsTheReplayOfItsCsv) {
  const std::string run = kOut + "/batch/run1";
  const std::vector<LogRow> flown = ReadLogCsv(run + "/log.csv");
  FlightCsvOptions options;
  test::WriteFlightLayoutCsv(flown, kOut + "/flight.csv", options.trackball_m_per_count);
  WriteFlightBag(flown, kOut + "/flight_bag", options);
  const std::string scenario = " --scenario " + run + "/scenario.yaml --force";
  const Result csv =
      Tacsim("replay " + kOut + "/flight.csv --out " + kOut + "/from_csv" + scenario);
  ASSERT_EQ(csv.status, 0) << csv.out;
  const Result bag =
      Tacsim("replay " + kOut + "/flight_bag --out " + kOut + "/from_bag" + scenario);
  ASSERT_EQ(bag.status, 0) << bag.out;
  EXPECT_NE(bag.out.find("(rosbag2, " + std::to_string(flown.size()) + " rows)"), std::string::npos)
      << bag.out;
  int compared = 0;
  for (const fs::directory_entry& entry : fs::directory_iterator(kOut + "/from_csv")) {
    const std::string file = entry.path().filename().string();
    if (file == "metrics.json") continue;
    EXPECT_EQ(FileText(kOut + "/from_bag/" + file), FileText(entry.path().string())) << file;
    ++compared;
  }
  EXPECT_GE(compared, 7) << "log.csv, scenario.yaml, events.csv and the TUM tracks";
  nlohmann::json a = ReadJson(kOut + "/from_csv/metrics.json");
  nlohmann::json b = ReadJson(kOut + "/from_bag/metrics.json");
  EXPECT_EQ(b["replay"]["layout"], "rosbag2");
  EXPECT_EQ(b["replay"]["bag"]["storage"], "sqlite3");
  EXPECT_EQ(b["replay"]["bag"]["rows_skipped"], 0);
  for (nlohmann::json* j : {&a, &b}) {
    for (const char* volatile_key : {"wall_time_s", "realtime_factor", "replay"})
      j->erase(volatile_key);
  }
  EXPECT_EQ(a, b) << "metrics.json apart from the timing and the replay block";
  const std::vector<LogRow> replayed = ReadLogCsv(kOut + "/from_bag/log.csv");
  ASSERT_EQ(replayed.size(), flown.size());
  for (size_t i = 0; i < flown.size(); ++i) {
    ASSERT_EQ(replayed[i].est_valid, flown[i].est_valid) << "row " << i;
    ASSERT_LT((replayed[i].p_SO_est - flown[i].p_SO_est).norm(), 1e-9) << "row " << i;
  }
}

TEST_F(CliTest, BagReplayNamesAMissingRoleAndABadMappingKey) {
  const std::string run = kOut + "/batch/run1";
  WriteFlightBag(ReadLogCsv(run + "/log.csv"), kOut + "/flight_bag", FlightCsvOptions{});
  const std::string mapping = kOut + "/mapping.yaml";
  std::ofstream(mapping) << "ee_imu:\n  topic: /ee/imu\n";
  const Result missing =
      Tacsim("replay " + kOut + "/flight_bag --mapping " + mapping + " --out " + kOut + "/missing");
  EXPECT_EQ(missing.status, 2) << missing.out;
  EXPECT_NE(missing.out.find("no topic '/ee/imu' for the role ee_imu (sensor_msgs/msg/Imu); the "
                             "bag has: /trackballX19/position (geometry_msgs/msg/PointStamped, "),
            std::string::npos)
      << missing.out;
  EXPECT_NE(missing.out.find("/imu/data (sensor_msgs/msg/Imu, "), std::string::npos) << missing.out;
  std::ofstream(mapping) << "trackball:\n  topik: /tb\n";
  const Result bad =
      Tacsim("replay " + kOut + "/flight_bag --mapping " + mapping + " --out " + kOut + "/bad");
  EXPECT_EQ(bad.status, 2) << bad.out;
  EXPECT_NE(bad.out.find(mapping + ":2:3: trackball.topik: unknown key 'topik'; did you mean "
                                   "'topic'?"),
            std::string::npos)
      << bad.out;
}

// `tacsim export` writes the run as the authors' bag with the truth on topics of its own; the
// replay of that bag reproduces the run's own estimate (p_SO within 1e-9 m)
TEST_F(CliTest, ExportOfARunReplaysToItsOwnEstimate) {
  const std::string run = kOut + "/batch/run1";
  const std::string bag = kOut + "/exported";
  const Result exported = Tacsim("export " + run + " --rosbag " + bag);
  ASSERT_EQ(exported.status, 0) << exported.out;
  const Result info = Tacsim("bag info " + bag);
  ASSERT_EQ(info.status, 0) << info.out;
  for (const char* topic :
       {"/trackballX19/position", "/joint_state", "/imu/data", "/mocap_pose", "/wall_pose",
        "/planner/in_contact", "/tacsim/truth/body_pose", "/tacsim/truth/tcp",
        "/tacsim/truth/wall_pose", "/tacsim/truth/joint_state"}) {
    EXPECT_NE(info.out.find(topic), std::string::npos) << topic << "\n" << info.out;
  }
  EXPECT_EQ(Tacsim("export " + run + " --rosbag " + bag).status, 2) << "an existing bag is kept";
  EXPECT_EQ(Tacsim("export " + run + " --rosbag " + bag + "2 --storage zip").status, 2);
  const Result mcap = Tacsim("export " + run + " --rosbag " + bag + "_mcap --storage mcap");
  ASSERT_EQ(mcap.status, 0) << mcap.out;
  const std::vector<LogRow> flown = ReadLogCsv(run + "/log.csv");
  for (const std::string& exported : {bag, bag + "_mcap"}) {
    const Result replay = Tacsim("replay " + exported + " --scenario " + run +
                                 "/scenario.yaml --out " + exported + "_replayed --force");
    ASSERT_EQ(replay.status, 0) << replay.out;
    const std::vector<LogRow> replayed = ReadLogCsv(exported + "_replayed/log.csv");
    ASSERT_EQ(replayed.size(), flown.size());
    for (size_t i = 0; i < flown.size(); ++i) {
      ASSERT_EQ(replayed[i].est_valid, flown[i].est_valid) << exported << " row " << i;
      ASSERT_LT((replayed[i].p_SO_est - flown[i].p_SO_est).norm(), 1e-9)
          << exported << " row " << i;
    }
  }
  EXPECT_EQ(FileText(bag + "_replayed/tcp_est.tum"), FileText(bag + "_mcap_replayed/tcp_est.tum"))
      << "both storages replay alike";
}

TEST_F(CliTest, BadInputExitsTwoNamingTheFile) {
  const std::string missing = kOut + "/no_such_log.csv";
  Result r = Tacsim("replay " + missing + " --out " + kOut + "/bad1");
  EXPECT_EQ(r.status, 2) << r.out;
  EXPECT_NE(r.out.find(missing), std::string::npos) << "names the missing log: " << r.out;

  const std::string garbage = kOut + "/garbage.csv";
  std::ofstream(garbage) << "a,b,c\n1,2,3\n";
  r = Tacsim("replay " + garbage + " --out " + kOut + "/bad2");
  EXPECT_EQ(r.status, 2) << r.out;
  EXPECT_NE(r.out.find(garbage + ":1:"), std::string::npos) << "names file:line: " << r.out;

  // a tacsim log with a broken third line
  const std::string broken_dir = kOut + "/broken";
  fs::create_directories(broken_dir);
  {
    std::ifstream in(kOut + "/batch/run1/log.csv");
    std::ofstream out(broken_dir + "/log.csv");
    std::string line;
    for (int i = 0; i < 5 && std::getline(in, line); ++i) {
      if (i == 2) line = "1.0,oops";
      out << line << '\n';
    }
  }
  r = Tacsim("replay " + broken_dir + "/log.csv --out " + kOut + "/bad3");
  EXPECT_EQ(r.status, 2) << r.out;
  EXPECT_NE(r.out.find(broken_dir + "/log.csv:3:"), std::string::npos) << r.out;

  const std::string empty_dir = kOut + "/empty_batch";
  fs::create_directories(empty_dir);
  r = Tacsim("report " + empty_dir);
  EXPECT_EQ(r.status, 2) << r.out;
  EXPECT_NE(r.out.find(empty_dir), std::string::npos) << "names the folder: " << r.out;
  r = Tacsim("calibrate " + empty_dir);
  EXPECT_EQ(r.status, 2) << r.out;
  EXPECT_NE(r.out.find(empty_dir), std::string::npos) << r.out;

  // a run folder whose metrics.json is malformed
  const std::string bad_metrics = kOut + "/bad_metrics";
  fs::create_directories(bad_metrics);
  std::ofstream(bad_metrics + "/metrics.json") << "{ not json";
  r = Tacsim("report " + bad_metrics);
  EXPECT_EQ(r.status, 2) << r.out;
  EXPECT_NE(r.out.find(bad_metrics + "/metrics.json"), std::string::npos) << r.out;
}

}  // namespace
}  // namespace tacsim::metrics
