// `--set key.path=value` overrides: values parsed as YAML, arrays, list indices, created
// sections, and problems attributed to the override.

#include "scenario/scenario_overrides.h"

#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include "scenario/scenario_io.h"
#include "scenario_test_util.h"

namespace tacsim {
namespace {

using test::kDesignExample;
using test::LoadError;
using ::testing::ElementsAre;
using ::testing::HasSubstr;

Scenario Load(const std::vector<std::string>& overrides) {
  return LoadScenarioString(kDesignExample, "example.yaml", overrides);
}

GTEST_TEST(ScenarioOverridesTest, SetsScalars) {
  const Scenario s = Load({"sensors.trackball.rate_hz=25", "mission.alignment=false",
                           "mission.trajectory.type=sine", "seed=42"});
  EXPECT_EQ(s.sensors.trackball.rate_hz, 25.0);
  EXPECT_FALSE(s.mission.alignment);
  EXPECT_EQ(s.mission.trajectory.type, "sine");
  EXPECT_EQ(s.seed, 42);
  // the rest of the file is untouched
  EXPECT_EQ(s.sensors.trackball.counts_per_rev, 425);
  EXPECT_EQ(s.faults.size(), 3u);
}

GTEST_TEST(ScenarioOverridesTest, SetsArrays) {
  const Scenario s = Load({"wall.position_m=[0,2.5]", "vehicle.start_position_m=[0.5, 0, 0]"});
  EXPECT_THAT(s.wall.position_m, ElementsAre(0.0, 2.5));
  EXPECT_THAT(s.vehicle.start_position_m, ElementsAre(0.5, 0.0, 0.0));
}

GTEST_TEST(ScenarioOverridesTest, SetsListEntriesByIndex) {
  const Scenario s = Load({"faults[0].severity=0.3", "faults[2].probability=0.2"});
  EXPECT_EQ(s.faults[0].severity, 0.3);
  EXPECT_EQ(s.faults[0].type, "slip");  // the entry's other keys stay
  EXPECT_EQ(s.faults[0].start_s, 40.0);
  EXPECT_EQ(s.faults[2].probability, 0.2);
}

GTEST_TEST(ScenarioOverridesTest, AppendsAndReplacesLists) {
  const Scenario appended = Load({"faults[3]={type: contact_loss, start_s: 50, end_s: 51}"});
  ASSERT_EQ(appended.faults.size(), 4u);
  EXPECT_EQ(appended.faults[3].type, "contact_loss");
  EXPECT_EQ(appended.faults[3].end_s, 51.0);
  EXPECT_TRUE(Load({"faults=[]"}).faults.empty());
  // a list the file does not have is created by index 0
  const Scenario created =
      LoadScenarioString("name: t\n", "t.yaml", {"faults[0].type=slip", "faults[0].severity=1"});
  ASSERT_EQ(created.faults.size(), 1u);
  EXPECT_EQ(created.faults[0].severity, 1.0);
}

GTEST_TEST(ScenarioOverridesTest, CreatesMissingSectionsAndMapEntries) {
  const Scenario s = LoadScenarioString(
      "name: t\n", "t.yaml",
      {"mission.trajectory.type=circle", "expect.coverage_pct.min=90", "physics={rate_hz: 500}"});
  EXPECT_EQ(s.mission.trajectory.type, "circle");
  EXPECT_EQ(s.expect.at("coverage_pct").min, 90.0);
  EXPECT_EQ(s.physics.rate_hz, 500);
}

GTEST_TEST(ScenarioOverridesTest, GivesAMissingName) {
  EXPECT_EQ(LoadScenarioString("seed: 2\n", "t.yaml", {"name=from_cli"}).name, "from_cli");
}

GTEST_TEST(ScenarioOverridesTest, LaterOverridesWin) {
  EXPECT_EQ(Load({"wall.yaw_deg=5", "wall.yaw_deg=-7"}).wall.yaw_deg, -7.0);
}

GTEST_TEST(ScenarioOverridesTest, UnknownKeyPathIsAttributedToTheOverride) {
  EXPECT_EQ(LoadError(kDesignExample, {"sensors.trackball.rate_hzz=5"}),
            "--set sensors.trackball.rate_hzz=5: sensors.trackball.rate_hzz: unknown key "
            "'rate_hzz'; did you mean 'rate_hz'?");
  EXPECT_EQ(LoadError(kDesignExample, {"sensorz.trackball.rate_hz=5"}),
            "--set sensorz.trackball.rate_hz=5: sensorz: unknown key 'sensorz'; did you mean "
            "'sensors'?");
  EXPECT_EQ(LoadError(kDesignExample, {"faults[0].severty=0.5"}),
            "--set faults[0].severty=0.5: faults[0].severty: unknown key 'severty'; did you mean "
            "'severity'?");
}

GTEST_TEST(ScenarioOverridesTest, TypeAndSemanticErrorsAreAttributedToTheOverride) {
  EXPECT_EQ(LoadError(kDesignExample, {"wall.position_m=[0,2,3]"}),
            "--set wall.position_m=[0,2,3]: wall.position_m: expected a sequence of 2 numbers, "
            "got 3 elements");
  EXPECT_EQ(LoadError(kDesignExample, {"faults[0].severity=high"}),
            "--set faults[0].severity=high: faults[0].severity: expected a number, got 'high'");
  EXPECT_THAT(LoadError(kDesignExample, {"sensors.trackball.rate_hz=30"}),
              HasSubstr("--set sensors.trackball.rate_hz=30: sensors.trackball.rate_hz: 30 Hz "
                        "does not divide the 1000 Hz physics rate"));
}

GTEST_TEST(ScenarioOverridesTest, FileAndOverrideErrorsTogether) {
  const ScenarioError e = test::LoadFailure("name: t\nseed: x\n", {"trials=0"});
  ASSERT_EQ(e.diagnostics().size(), 2u);
  EXPECT_EQ(e.diagnostics()[0].ToString(), "bad.yaml:2:7: seed: expected an integer, got 'x'");
  EXPECT_EQ(e.diagnostics()[1].ToString(), "--set trials=0: trials: must be >= 1, got 0");
}

GTEST_TEST(ScenarioOverridesTest, MalformedOverrides) {
  EXPECT_EQ(LoadError(kDesignExample, {"wall.yaw_deg"}),
            "--set wall.yaw_deg: expected --set key.path=value");
  EXPECT_THAT(LoadError(kDesignExample, {"wall..yaw_deg=3"}),
              HasSubstr("--set wall..yaw_deg=3: invalid key path 'wall..yaw_deg'"));
  EXPECT_THAT(LoadError(kDesignExample, {"faults[x].type=slip"}),
              HasSubstr("invalid key path 'faults[x].type'"));
  EXPECT_THAT(LoadError(kDesignExample, {"wall.position_m=[0,"}),
              HasSubstr("--set wall.position_m=[0,: wall.position_m: malformed YAML value: "));
  EXPECT_EQ(LoadError(kDesignExample, {"faults[5].severity=0.1"}),
            "--set faults[5].severity=0.1: faults: index 5 is out of range: 'faults' has 3 "
            "entries (index 3 appends one)");
  EXPECT_EQ(LoadError(kDesignExample, {"seed.value=1"}),
            "--set seed.value=1: seed: cannot set a key inside 'seed': it is '1', not a map");
  EXPECT_EQ(LoadError(kDesignExample, {"wall[0]=1"}),
            "--set wall[0]=1: wall: cannot set a key inside 'wall': it is a map, not a list");
}

GTEST_TEST(ScenarioOverridesTest, RecordsOriginsOfSetAndCreatedKeys) {
  YAML::Node root = YAML::Load("name: t\nwall: {yaw_deg: 3}\n");
  KeyLocations origins("--set");
  std::vector<Diagnostic> errors;
  ApplyOverrides({"wall.yaw_deg=4", "mission.trajectory.type=sine"}, &root, &origins, &errors);
  EXPECT_TRUE(errors.empty());
  EXPECT_EQ(root["wall"]["yaw_deg"].as<double>(), 4.0);
  EXPECT_EQ(root["mission"]["trajectory"]["type"].as<std::string>(), "sine");
  ASSERT_NE(origins.Find("wall.yaw_deg"), nullptr);
  EXPECT_EQ(origins.Find("wall.yaw_deg")->file, "--set wall.yaw_deg=4");
  EXPECT_EQ(origins.Find("wall"), nullptr);  // it was in the file
  ASSERT_NE(origins.Find("mission"), nullptr);
  EXPECT_EQ(origins.Find("mission")->file, "--set mission.trajectory.type=sine");
}

}  // namespace
}  // namespace tacsim
