// run.mcap of a synthetic run (metrics/run_mcap.h), read back with tacsim's own MCAP reader: every
// topic has its schema and the counts of the rows, the contact phase and the events; /tacsim/log
// holds the file's numbers (nan as null); the plate frame is the pivot p_BE(d) turned by theta;
// the physical truth (/tacsim/truth/*) and the motion capture the vehicle received
// (/tacsim/mocap/*, none in a mocap_dropout) are topics apart, and the simulated tip in S is the
// true p_WO in the frame of the paths; a run without contact has no S, poses or paths. Foxglove's
// libraries judge the same files in tests/foxglove.

#include "metrics/run_mcap.h"

#include <gtest/gtest.h>

#include <cmath>
#include <filesystem>
#include <map>
#include <nlohmann/json.hpp>

#include "metrics/contact_truth.h"
#include "rosbag/mcap.h"

namespace tacsim::metrics {
namespace {
namespace fs = std::filesystem;

RunMcapInput SyntheticRun() {
  RunMcapInput in;
  in.columns = {"t_s", "true_d_m", "est_valid"};
  for (int i = 0; i < 4; ++i) {
    LogRow row;
    row.t_us = 50000 * i;
    row.d_m = -0.001 * i;
    row.theta_rad = 0.1 * i;
    row.est_valid = i >= 2;
    row.p_SO_est = Eigen::Vector3d(0.01 * i, 0, 0);
    in.rows.push_back(row);
    in.lines.push_back(std::to_string(0.05 * i) + "," +
                       (i == 3 ? "nan" : "-0.00" + std::to_string(i)) + "," + (i >= 2 ? "1" : "0"));
  }
  in.events = {{50000, "contact_detected", ""},
               {100000, "fault_start", "faults[0] slip"},
               {150000, "fault_stop", "faults[0] slip"},
               {400000, "state_changed", "LAND->DONE"}};
  in.phase.t_contact_us = 50000;
  return in;
}

std::map<std::string, std::vector<nlohmann::json>> ReadBack(
    const std::string& path, std::map<std::string, std::string>* schema) {
  std::map<std::string, std::vector<nlohmann::json>> messages;
  rosbag::ReadMcapFile(
      path, [&](const rosbag::McapChannel& c) { (*schema)[c.topic] = c.schema_name; },
      [&](const rosbag::McapMessage& m) {
        messages[*m.topic].push_back(nlohmann::json::parse(m.data, m.data + m.size));
      });
  return messages;
}

TEST(RunMcap, TopicsCountsAndValuesOfASyntheticRun) {
  const std::string path = (fs::temp_directory_path() / "tacsim_run_mcap_test.mcap").string();
  WriteRunMcap(SyntheticRun(), path);
  std::map<std::string, std::string> schema;
  auto messages = ReadBack(path, &schema);
  EXPECT_EQ(schema.size(), RunMcapTopics().size());
  EXPECT_EQ(schema["/tacsim/tf/body"], "foxglove.FrameTransform");
  EXPECT_EQ(schema["/tacsim/scene"], "foxglove.SceneUpdate");
  EXPECT_EQ(schema["/tacsim/events"], "foxglove.Log");
  EXPECT_EQ(messages["/tacsim/log"].size(), 4u);
  EXPECT_EQ(messages["/tacsim/tf/plate"].size(), 4u);
  EXPECT_EQ(messages["/tacsim/tcp/true"].size(), 3u);      // rows from t_c
  EXPECT_EQ(messages["/tacsim/tcp/estimate"].size(), 2u);  // rows with a valid estimate
  EXPECT_EQ(messages["/tacsim/path/tcp_estimate"].at(0)["poses"].size(), 2u);
  EXPECT_EQ(messages["/tacsim/events"].size(), 4u);
  EXPECT_EQ(messages["/tacsim/faults"].size(), 2u);
  EXPECT_EQ(messages["/tacsim/faults"][0]["level"], 3);
  EXPECT_EQ(messages["/tacsim/events"][3]["line"], 5);
  const nlohmann::json& row1 = messages["/tacsim/log"][1];
  EXPECT_EQ(row1["true_d_m"].get<double>(), -0.001);
  EXPECT_TRUE(messages["/tacsim/log"][3]["true_d_m"].is_null());
  // the plate of row 2: the pivot p_BE0 - e_y d, rotated by Rz(0.2)
  const nlohmann::json& plate = messages["/tacsim/tf/plate"][2];
  EXPECT_EQ(plate["parent_frame_id"], "body");
  EXPECT_DOUBLE_EQ(plate["translation"]["y"].get<double>(), -0.429 + 0.002);
  EXPECT_NEAR(plate["rotation"]["z"].get<double>(), std::sin(0.1), 1e-15);
  EXPECT_EQ(plate["timestamp"]["nsec"], 100000000);
  const auto& entities = messages["/tacsim/scene"].at(0)["entities"];
  ASSERT_EQ(entities.size(), 3u);
  EXPECT_EQ(entities[1]["spheres"].size(), 2u);
}

Eigen::Vector3d PositionOf(const nlohmann::json& pose_in_frame) {
  const nlohmann::json& p = pose_in_frame["pose"]["position"];
  return {p["x"].get<double>(), p["y"].get<double>(), p["z"].get<double>()};
}

TEST(RunMcap, MotionCaptureAndPhysicalTruthAreTopicsApart) {
  RunMcapInput in = SyntheticRun();
  for (size_t i = 0; i < in.rows.size(); ++i) {
    LogRow& row = in.rows[i];
    row.p_WB = Eigen::Vector3d(1.0 + 0.01 * i, 2.0, 1.5);
    row.p_WO = Eigen::Vector3d(1.0 + 0.01 * i, 2.4, 1.5);
    row.mocap_p_WB = row.p_WB + Eigen::Vector3d(0.0003, -0.0002, 0.0001);  // noise and latency
    row.mocap_p_W_wall = Eigen::Vector3d(1.0, 3.0, 0.0);
  }
  in.rows[2].fault_flags = 0b10;  // faults[1], a mocap_dropout: the vehicle received nothing
  in.mocap_dropout_flags = 0b10;
  const std::string path = (fs::temp_directory_path() / "tacsim_run_mcap_mocap.mcap").string();
  WriteRunMcap(in, path);
  std::map<std::string, std::string> schema;
  auto messages = ReadBack(path, &schema);
  EXPECT_EQ(schema["/tacsim/mocap/body"], "foxglove.PoseInFrame");
  EXPECT_EQ(schema["/tacsim/truth/body"], "foxglove.PoseInFrame");
  ASSERT_EQ(messages["/tacsim/truth/body"].size(), 4u);
  ASSERT_EQ(messages["/tacsim/truth/tcp"].size(), 4u);
  EXPECT_EQ(messages["/tacsim/truth/wall"].size(), 4u);
  ASSERT_EQ(messages["/tacsim/mocap/body"].size(), 3u);  // rows 0, 1, 3
  EXPECT_EQ(messages["/tacsim/mocap/wall"].size(), 3u);
  EXPECT_EQ(messages["/tacsim/mocap/body"][2]["timestamp"]["nsec"], 150000000);
  EXPECT_EQ(messages["/tacsim/mocap/body"][0]["frame_id"], "world");
  EXPECT_EQ(PositionOf(messages["/tacsim/mocap/body"][1]), in.rows[1].mocap_p_WB);
  EXPECT_EQ(PositionOf(messages["/tacsim/truth/body"][1]), in.rows[1].p_WB);
  EXPECT_EQ(PositionOf(messages["/tacsim/truth/tcp"][3]), in.rows[3].p_WO);
  EXPECT_EQ(PositionOf(messages["/tacsim/mocap/wall"][0]), in.rows[0].mocap_p_W_wall);
  // the simulated tip in S (the paths' frame, at the contact row 1): R_WS^T (p_WO - p_WS)
  const TrueWallFrame frame = TrueWallFrameAt(in.rows[1], in.scene.ee);
  ASSERT_EQ(messages["/tacsim/tcp/physical"].size(), 3u);
  EXPECT_EQ(messages["/tacsim/tcp/physical"][0]["frame_id"], "S");
  for (size_t k = 0; k < 3; ++k) {
    const Eigen::Vector3d want = frame.R_WS.transpose() * (in.rows[1 + k].p_WO - frame.p_WS);
    EXPECT_LT((PositionOf(messages["/tacsim/tcp/physical"][k]) - want).norm(), 1e-15) << k;
  }
  EXPECT_EQ(messages["/tacsim/path/tcp_physical"].at(0)["poses"].size(), 3u);
}

TEST(RunMcap, ARunWithoutContactHasNoWallFrameOrPaths) {
  RunMcapInput in = SyntheticRun();
  in.phase.t_contact_us = -1;
  const std::string path = (fs::temp_directory_path() / "tacsim_run_mcap_nocontact.mcap").string();
  WriteRunMcap(in, path);
  std::map<std::string, std::string> schema;
  auto messages = ReadBack(path, &schema);
  EXPECT_EQ(messages.count("/tacsim/tf/S"), 0u);
  EXPECT_EQ(messages.count("/tacsim/path/tcp_true"), 0u);
  EXPECT_EQ(messages.count("/tacsim/tcp/physical"), 0u);
  EXPECT_EQ(messages["/tacsim/log"].size(), 4u);
  EXPECT_EQ(messages["/tacsim/mocap/body"].size(), 4u);
}

}  // namespace
}  // namespace tacsim::metrics
