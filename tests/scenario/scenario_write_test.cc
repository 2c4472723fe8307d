// Writing the resolved scenario.yaml: every field written, docs as comments, and write -> read
// giving an identical Scenario.

#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include <filesystem>

#include "scenario/scenario_io.h"
#include "scenario_test_util.h"

namespace tacsim {
namespace {

using test::FieldList;
using test::kDesignExample;
using ::testing::HasSubstr;

Scenario RoundTrip(const Scenario& scenario) {
  return LoadScenarioString(ScenarioToYaml(scenario), "resolved.yaml");
}

GTEST_TEST(ScenarioWriteTest, WritesEveryFieldWithDefaultsAndDocs) {
  Scenario s;
  s.name = "defaults";
  const std::string yaml = ScenarioToYaml(s);
  EXPECT_THAT(yaml, HasSubstr("\nname: defaults"));
  EXPECT_THAT(yaml, HasSubstr("# scenario name (required)"));
  EXPECT_THAT(yaml, HasSubstr("\nphysics:"));
  EXPECT_THAT(yaml, HasSubstr("\n  rate_hz: 1000 "));
  EXPECT_THAT(yaml, HasSubstr("# physics step rate [Hz]; must divide 1000000"));
  EXPECT_THAT(yaml, HasSubstr("\n  contact_solimp: [0.95, 0.99, 0.0001]"));
  EXPECT_THAT(yaml, HasSubstr("\n    rate_hz: 20.0 "));
  EXPECT_THAT(yaml, HasSubstr("\n  position_m: [0.0, 2.0]"));
  EXPECT_THAT(yaml, HasSubstr("\n    type: line "));
  EXPECT_THAT(yaml, HasSubstr("\nfaults: []"));
  EXPECT_THAT(yaml, HasSubstr("\nexpect: {}"));
  EXPECT_THAT(yaml, HasSubstr("\npaper_set: \"\""));
  // one line per leaf key (plus the header and the section lines)
  size_t leaves = 0;
  for (const auto& field : FieldList::Of(s)) {
    if (field.first.find('[') == std::string::npos) ++leaves;  // arrays are one line
  }
  EXPECT_GT(leaves, 100u);
  EXPECT_EQ(RoundTrip(s).name, "defaults");
}

GTEST_TEST(ScenarioWriteTest, WritesListsAndMaps) {
  const std::string yaml = ScenarioToYaml(LoadScenarioString(kDesignExample, "example.yaml"));
  EXPECT_THAT(yaml, HasSubstr("\nfaults:"));
  EXPECT_THAT(yaml, HasSubstr("\n  - type: slip "));
  EXPECT_THAT(yaml, HasSubstr("\n    start_s: 40.0 "));
  EXPECT_THAT(yaml, HasSubstr("\n  - type: tick_loss "));
  EXPECT_THAT(yaml, HasSubstr("\n  coverage_pct:\n    min: 90.0 "));
  EXPECT_THAT(yaml, HasSubstr("\n    max: null "));
}

GTEST_TEST(ScenarioWriteTest, DesignExampleRoundTrips) {
  const Scenario original = LoadScenarioString(kDesignExample, "example.yaml");
  const Scenario again = RoundTrip(original);
  EXPECT_EQ(FieldList::Of(again), FieldList::Of(original));
  // and the text is a fixed point
  EXPECT_EQ(ScenarioToYaml(again), ScenarioToYaml(original));
}

GTEST_TEST(ScenarioWriteTest, TrickyValuesRoundTripExactly) {
  Scenario s = LoadScenarioString(kDesignExample, "example.yaml");
  s.name = "run: #1 \"quoted\" 'and' {braces}";
  s.seed = -(int64_t{1} << 53) - 1;
  s.wall.friction = 0.1 + 0.2;
  s.wall.yaw_deg = -1.0 / 3.0;
  s.sensors.body_imu.gyro_noise_density = 1e-300;
  s.vehicle.start_position_m = {-0.0, 0.1, 5e-324};
  s.mission.trajectory.speed_mps = 0.123456789012345678;
  s.paper_set = "set5";
  s.faults[1].end_s = 1e20;
  // map keys with YAML-significant characters (the bool-like and spaced keys of the archive are
  // covered in yaml_read_archive_test; expect: only takes metric names)
  s.expect["on_track_pct@0.1.p90"].max = -2.5;
  s.expect["off_track_pct"].band = 0.0;
  s.expect["off_track_pct"].min_length_m = 0.25;
  const Scenario again = RoundTrip(s);
  EXPECT_EQ(FieldList::Of(again), FieldList::Of(s)) << ScenarioToYaml(s);
}

GTEST_TEST(ScenarioWriteTest, SaveThenLoadFile) {
  const std::filesystem::path dir = std::filesystem::temp_directory_path() / "tacsim_scn_write";
  std::filesystem::create_directories(dir);
  const std::string path = (dir / "scenario.yaml").string();
  const Scenario original = LoadScenarioString(kDesignExample, "example.yaml");
  SaveScenario(original, path);
  EXPECT_EQ(FieldList::Of(LoadScenarioFile(path)), FieldList::Of(original));
  std::filesystem::remove_all(dir);
}

GTEST_TEST(ScenarioWriteTest, SaveToAnUnwritablePathNamesIt) {
  Scenario s;
  s.name = "x";
  try {
    SaveScenario(s, "/nonexistent/dir/scenario.yaml");
    ADD_FAILURE() << "expected a std::runtime_error";
  } catch (const std::runtime_error& e) {
    EXPECT_THAT(e.what(), HasSubstr("cannot write scenario file '/nonexistent/dir/scenario.yaml'"));
  }
}

}  // namespace
}  // namespace tacsim
