// run.mcap of a synthetic run (metrics/run_mcap.h), read back with tacsim's own MCAP reader: every
// topic has its schema and the counts of the rows, the contact phase and the events; /tacsim/log
// holds the file's numbers (nan as null); the plate frame is the pivot p_BE(d) turned by theta;
// a run without contact has no S, poses or paths. Foxglove's libraries judge the same files in
// tests/foxglove.

#include "metrics/run_mcap.h"

#include <gtest/gtest.h>

#include <cmath>
#include <filesystem>
#include <map>
#include <nlohmann/json.hpp>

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

TEST(RunMcap, ARunWithoutContactHasNoWallFrameOrPaths) {
  RunMcapInput in = SyntheticRun();
  in.phase.t_contact_us = -1;
  const std::string path = (fs::temp_directory_path() / "tacsim_run_mcap_nocontact.mcap").string();
  WriteRunMcap(in, path);
  std::map<std::string, std::string> schema;
  auto messages = ReadBack(path, &schema);
  EXPECT_EQ(messages.count("/tacsim/tf/S"), 0u);
  EXPECT_EQ(messages.count("/tacsim/path/tcp_true"), 0u);
  EXPECT_EQ(messages["/tacsim/log"].size(), 4u);
}

}  // namespace
}  // namespace tacsim::metrics
