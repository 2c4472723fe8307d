// The flight record's text: a configuration and a tick written and read back give the same bits,
// and a damaged line is refused with its line number.

#include "onboard/flight_record.h"

#include <gtest/gtest.h>

#include <sstream>
#include <string>

namespace tacsim::onboard {
namespace {

std::vector<std::string> Lines(const std::string& text) {
  std::vector<std::string> lines;
  std::istringstream in(text);
  for (std::string line; std::getline(in, line);) lines.push_back(line);
  return lines;
}

TEST(FlightRecord, ConfigurationAndSetupReadBackBitForBit) {
  FlightStackConfig config;
  config.estimator.k_scale = 1.0 / 3.0;
  config.estimator.fusion = "dual_ball";
  config.mission.feedback = "tactile";
  config.mission.trajectory.speed_mps = 0.1 + 0.2;  // not exactly 0.3
  config.flight_control.pos_p = {1.1, 2.2, 3.3};
  config.airframe.mass_kg = 2.1234567890123456;
  config.airframe.inertia_B_kgm2(0, 1) = 1e-5;
  config.airframe.rotors[2].yaw_sign = -1.0;
  config.loop_rate_hz = 2000;
  control::MissionSetup setup;
  setup.p_WO_approach_target = Eigen::Vector3d(0.1, -2.0 / 3.0, 1.0);
  setup.approach_yaw_rad = 3.0;
  FlightRecordReader reader;
  for (const std::string& line : Lines(FormatFlightRecordHeader(config, setup))) {
    FlightRecordReader::LineKind kind;
    std::string error;
    ASSERT_TRUE(reader.ReadLine(line, &kind, &error)) << error;
  }
  const FlightStackConfig& read = reader.config();
  EXPECT_EQ(read.estimator.k_scale, config.estimator.k_scale);
  EXPECT_EQ(read.estimator.fusion, "dual_ball");
  EXPECT_EQ(read.mission.feedback, "tactile");
  EXPECT_EQ(read.mission.trajectory.speed_mps, config.mission.trajectory.speed_mps);
  EXPECT_EQ(read.flight_control.pos_p, config.flight_control.pos_p);
  EXPECT_EQ(read.airframe.mass_kg, config.airframe.mass_kg);
  EXPECT_EQ(read.airframe.inertia_B_kgm2, config.airframe.inertia_B_kgm2);
  EXPECT_EQ(read.airframe.rotors[2].yaw_sign, -1.0);
  EXPECT_EQ(read.loop_rate_hz, 2000);
  EXPECT_EQ(reader.setup().p_WO_approach_target, setup.p_WO_approach_target);
  ASSERT_TRUE(reader.setup().approach_yaw_rad.has_value());
  EXPECT_EQ(*reader.setup().approach_yaw_rad, 3.0);
}

TEST(FlightRecord, TickReadsBackWithOnlyItsNewStreams) {
  FlightRecordTick tick;
  tick.tick = 1234;
  tick.mocap_link_up = false;
  tick.fresh.joints = true;
  tick.fresh.mocap_body = true;
  tick.latest.joints.t_us = 1200000;
  tick.latest.joints.theta_rad = -0.1 / 3.0;
  tick.latest.mocap_body.q_W = Eigen::Quaterniond(0.5, -0.5, 0.5, 0.5);
  tick.latest.ee_attitude.phi_rad = 9.0;  // not new: not written
  tick.rotor_thrust_n = {1.0 / 7.0, 2.0, 3.0, 4.0};
  tick.mission_state = 5;
  tick.estimate_new = true;
  tick.estimate_valid = true;
  tick.p_SB = Eigen::Vector3d(1e-300, -0.0, 2.0 / 3.0);
  FlightRecordReader reader;
  FlightRecordReader::LineKind kind;
  std::string error;
  ASSERT_TRUE(reader.ReadLine("tacsim-flight-record 1", &kind, &error)) << error;
  const std::string line = FormatFlightRecordTick(tick);
  ASSERT_TRUE(reader.ReadLine(line.substr(0, line.size() - 1), &kind, &error)) << error;
  ASSERT_EQ(kind, FlightRecordReader::LineKind::kTick);
  const FlightRecordTick& read = reader.tick();
  EXPECT_EQ(read.tick, 1234);
  EXPECT_FALSE(read.mocap_link_up);
  EXPECT_TRUE(read.fresh.joints && read.fresh.mocap_body);
  EXPECT_FALSE(read.fresh.ee_attitude || read.fresh.trackball[0] || read.fresh.body_imu);
  EXPECT_EQ(read.latest.joints.theta_rad, tick.latest.joints.theta_rad);
  EXPECT_EQ(read.latest.mocap_body.q_W.coeffs(), tick.latest.mocap_body.q_W.coeffs());
  EXPECT_EQ(read.latest.ee_attitude.phi_rad, 0.0) << "a stream not flagged new was read";
  EXPECT_EQ(read.rotor_thrust_n, tick.rotor_thrust_n);
  EXPECT_EQ(read.mission_state, 5);
  EXPECT_TRUE(read.estimate_new && read.estimate_valid);
  EXPECT_EQ(read.p_SB, tick.p_SB);
}

TEST(FlightRecord, RefusesDamagedLinesNamingTheLine) {
  FlightRecordReader reader;
  FlightRecordReader::LineKind kind;
  std::string error;
  EXPECT_FALSE(reader.ReadLine("something else", &kind, &error));
  EXPECT_NE(error.find("line 1"), std::string::npos) << error;
  ASSERT_TRUE(reader.ReadLine("tacsim-flight-record 1", &kind, &error));
  EXPECT_FALSE(reader.ReadLine("config estimator.no_such_key 1", &kind, &error));
  EXPECT_NE(error.find("line 3"), std::string::npos) << error;
  EXPECT_NE(error.find("no_such_key"), std::string::npos) << error;
  EXPECT_FALSE(reader.ReadLine("config estimator.k_scale abc", &kind, &error));
  EXPECT_FALSE(reader.ReadLine("tick 5 1 joints 1 2 out 1 2 3 4 0", &kind, &error));
  EXPECT_NE(error.find("joints"), std::string::npos) << error;
  EXPECT_FALSE(reader.ReadLine("tick 5 1 out 1 2 3", &kind, &error));
  EXPECT_FALSE(reader.ReadLine("tick 5 1 tb 1 2 3 4 5 6", &kind, &error));
}

}  // namespace
}  // namespace tacsim::onboard
