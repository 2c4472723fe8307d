// The bag mapping file of `tacsim replay BAG --mapping FILE`: the defaults are the authors'
// topics, each key sets what docs/rosbag.md says, and a bad key or value is an error naming
// file:line:col and the key, every problem at once, as the scenario reader reports them.

#include "scenario/bag_mapping_file.h"

#include <gtest/gtest.h>

#include <cmath>

namespace tacsim {
namespace {

std::string ErrorOf(const std::string& yaml) {
  try {
    LoadBagMappingString(yaml, "map.yaml");
  } catch (const ScenarioError& e) {
    return e.what();
  }
  return "";
}

TEST(BagMappingFileTest, AnEmptyFileIsTheAuthorsLayout) {
  const metrics::BagMapping m = LoadBagMappingString("", "map.yaml");
  EXPECT_EQ(m.trackball_topic, "/trackballX19/position");
  EXPECT_EQ(m.trackball_x13_topic, "/trackballX13/position");
  EXPECT_EQ(m.joints_topic, "/joint_state");
  EXPECT_EQ(m.imu_topic, "/imu/data");
  EXPECT_EQ(m.body.topic, "/mocap_pose");
  EXPECT_EQ(m.wall.topic, "/wall_pose");
  EXPECT_EQ(m.in_contact_topic, "/planner/in_contact");
  EXPECT_EQ(m.trackball_axes, "x=+Y,z=+X");
  EXPECT_FALSE(m.revolute_paper_sign);
}

TEST(BagMappingFileTest, EveryKeySetsItsField) {
  const metrics::BagMapping m = LoadBagMappingString(
      "stamp: receive\n"
      "trackball: {topic: /tb/pos, units: counts, axes: 'x=-X,z=+Y'}\n"
      "joints: {topic: /ee/joints, linear: 2, revolute: yaw, linear_units: mm,\n"
      "         revolute_units: deg, revolute_sign: paper, linear_positive: compression}\n"
      "ee_imu: {topic: /ee/imu, quaternion_order: wxyz}\n"
      "body_pose: {topic: /vrpn/uav, position_units: mm}\n"
      "wall_pose: {topic: /vrpn/wall, quaternion_order: wxyz}\n"
      "in_contact: {topic: null}\n"
      "trackball_x13: {topic: /tb2/pos}\n",
      "map.yaml");
  EXPECT_EQ(m.source, "map.yaml");
  EXPECT_EQ(m.stamp, metrics::BagStamp::kReceive);
  EXPECT_EQ(m.trackball_topic, "/tb/pos");
  EXPECT_TRUE(m.trackball_in_counts);
  EXPECT_EQ(m.trackball_axes, "x=-X,z=+Y");
  EXPECT_EQ(m.joints_topic, "/ee/joints");
  EXPECT_EQ(m.linear_joint, "");
  EXPECT_EQ(m.linear_index, 2);
  EXPECT_EQ(m.revolute_joint, "yaw");
  EXPECT_DOUBLE_EQ(m.linear_scale, 1e-3);
  EXPECT_DOUBLE_EQ(m.revolute_scale, std::acos(-1.0) / 180.0);
  EXPECT_TRUE(m.revolute_paper_sign);
  EXPECT_TRUE(m.linear_compression_positive);
  EXPECT_EQ(m.imu_topic, "/ee/imu");
  EXPECT_EQ(m.imu_quaternion_order, metrics::QuaternionOrder::kWxyz);
  EXPECT_EQ(m.body.topic, "/vrpn/uav");
  EXPECT_DOUBLE_EQ(m.body.position_scale, 1e-3);
  EXPECT_EQ(m.wall.quaternion_order, metrics::QuaternionOrder::kWxyz);
  EXPECT_EQ(m.in_contact_topic, "") << "no contact topic: --t-contact gives it";
  EXPECT_EQ(m.trackball_x13_topic, "/tb2/pos");
  EXPECT_EQ(LoadBagMappingString("trackball_x13: {topic: null}\n", "map.yaml").trackball_x13_topic,
            "")
      << "no X13 trackball";
}

TEST(BagMappingFileTest, BadKeysAndValuesNameFileLineColumnAndKey) {
  const std::string what = ErrorOf(
      "trackball:\n"
      "  topik: /tb\n"
      "joints: {revolute_units: grad}\n"
      "imu: {topic: /imu}\n"
      "body_pose: {topic: mocap}\n"
      "wall_pose: {quaternion_order: [w, x]}\n");
  EXPECT_NE(what.find("map.yaml:2:3: trackball.topik: unknown key 'topik'; did you mean 'topic'?"),
            std::string::npos)
      << what;
  EXPECT_NE(what.find("map.yaml:3:26: joints.revolute_units: 'grad' is not one of rad, deg"),
            std::string::npos)
      << what;
  EXPECT_NE(what.find("map.yaml:4:1: imu: unknown key 'imu'"), std::string::npos) << what;
  EXPECT_NE(what.find("map.yaml:5:20: body_pose.topic: a topic name starts with '/': 'mocap'"),
            std::string::npos)
      << what;
  EXPECT_NE(what.find("map.yaml:6:31: wall_pose.quaternion_order: expected a scalar"),
            std::string::npos)
      << what;
  EXPECT_NE(ErrorOf("trackball: {axes: 'x=+Y,z=+Y'}\n").find("map.yaml:1:19: trackball.axes: "),
            std::string::npos);
  EXPECT_NE(ErrorOf("trackball: [1, 2\n").find("map.yaml:"), std::string::npos) << "malformed";
  EXPECT_NE(ErrorOf("- a\n").find("map.yaml:1:1: a mapping file is a map"), std::string::npos);
}

}  // namespace
}  // namespace tacsim
