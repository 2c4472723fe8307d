// Reading scenario files: the documented example scenario, defaults, and the file:line:col messages
// of every reading error kind.

#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include <filesystem>
#include <fstream>

#include "scenario/scenario_io.h"
#include "scenario_test_util.h"

namespace tacsim {
namespace {

using test::kDesignExample;
using test::LoadError;
using test::LoadFailure;
using test::Named;
using ::testing::ElementsAre;
using ::testing::HasSubstr;

std::vector<std::string> Lines(const ScenarioError& e) {
  std::vector<std::string> lines;
  for (const Diagnostic& d : e.diagnostics()) lines.push_back(d.ToString());
  return lines;
}

GTEST_TEST(ScenarioReadTest, DesignExampleReadsRight) {
  const Scenario s = LoadScenarioString(kDesignExample, "example.yaml");
  EXPECT_EQ(s.name, "set2_line_0deg");
  EXPECT_EQ(s.seed, 1);
  EXPECT_EQ(s.trials, 8);
  EXPECT_EQ(s.duration_s, 120.0);
  EXPECT_EQ(s.wall.yaw_deg, 0.0);
  EXPECT_THAT(s.wall.position_m, ElementsAre(0.0, 2.0));
  EXPECT_EQ(s.wall.friction, 0.8);
  EXPECT_EQ(s.randomize.wall_yaw_deg, 0.0);
  EXPECT_EQ(s.randomize.initial_yaw_deg, 0.0);
  EXPECT_TRUE(s.mission.alignment);
  EXPECT_TRUE(s.mission.distance_control);
  EXPECT_EQ(s.mission.trajectory.type, "line");
  EXPECT_EQ(s.mission.trajectory.speed_mps, 0.1);
  EXPECT_EQ(s.mission.trajectory.length_m, 1.0);
  EXPECT_EQ(s.mission.trajectory.direction_deg, 0.0);
  EXPECT_EQ(s.mission.trajectory.amplitude_m, 0.2);
  EXPECT_EQ(s.mission.trajectory.wavelength_m, 1.0);
  EXPECT_EQ(s.sensors.trackball.rate_hz, 20.0);
  EXPECT_EQ(s.sensors.trackball.counts_per_rev, 425);
  EXPECT_EQ(s.sensors.trackball.ball_diameter_m, 0.019);
  EXPECT_EQ(s.sensors.encoders.rate_hz, 25.0);
  EXPECT_EQ(s.sensors.mocap.rate_hz, 120.0);
  EXPECT_EQ(s.estimator.k_scale, 1.0);
  EXPECT_EQ(s.estimator.phi_offset_deg, 0.0);
  EXPECT_EQ(s.estimator.median_window, 1);

  ASSERT_EQ(s.faults.size(), 3u);
  EXPECT_EQ(s.faults[0].type, "slip");
  EXPECT_EQ(s.faults[0].start_s, 40.0);
  EXPECT_EQ(s.faults[0].end_s, 43.0);
  EXPECT_EQ(s.faults[0].severity, 0.8);
  EXPECT_EQ(s.faults[1].type, "tick_loss");
  EXPECT_EQ(s.faults[1].probability, 0.05);
  EXPECT_EQ(s.faults[1].start_s, 0.0);  // defaults of the entry
  EXPECT_EQ(s.faults[1].end_s, -1.0);
  EXPECT_EQ(s.faults[2].type, "encoder_read_failure");
  EXPECT_EQ(s.faults[2].probability, 0.01);

  ASSERT_EQ(s.expect.size(), 4u);
  EXPECT_EQ(s.expect.at("coverage_pct").min, 90.0);
  EXPECT_FALSE(s.expect.at("coverage_pct").max.has_value());
  EXPECT_EQ(s.expect.at("on_track_pct").band, 5.0);
  EXPECT_EQ(s.expect.at("off_track_pct").band, 2.5);
  EXPECT_EQ(s.expect.at("yaw_error_deg_mean").min, -6.0);
  EXPECT_EQ(s.expect.at("yaw_error_deg_mean").max, 6.0);

  // keys the file does not give keep the struct defaults
  const Scenario defaults;
  EXPECT_EQ(s.physics.rate_hz, defaults.physics.rate_hz);
  EXPECT_EQ(s.vehicle.mass_kg, defaults.vehicle.mass_kg);
  EXPECT_EQ(s.sensors.ee_imu.rate_hz, defaults.sensors.ee_imu.rate_hz);
  EXPECT_EQ(s.flight_control.attitude_rate_hz, defaults.flight_control.attitude_rate_hz);
  EXPECT_EQ(s.paper_set, "");
}

GTEST_TEST(ScenarioReadTest, RecordsKeyLocations) {
  KeyLocations locations;
  LoadScenarioString(kDesignExample, "example.yaml", {}, &locations);
  EXPECT_EQ(locations.file(), "example.yaml");
  ASSERT_NE(locations.Find("sensors.trackball.rate_hz"), nullptr);
  EXPECT_EQ(locations.Find("sensors.trackball.rate_hz")->ToString(), "example.yaml:23:24");
  ASSERT_NE(locations.Find("faults[1].type"), nullptr);
  EXPECT_EQ(locations.Find("faults[1].type")->ToString(), "example.yaml:32:12");
  ASSERT_NE(locations.Find("wall.position_m[1]"), nullptr);
  EXPECT_EQ(locations.Find("wall.position_m[1]")->ToString(), "example.yaml:7:21");
  EXPECT_EQ(locations.Find("expect.off_track_pct.band")->ToString(), "example.yaml:37:25");
  EXPECT_EQ(locations.Find("physics.rate_hz"), nullptr);  // a default
}

GTEST_TEST(ScenarioReadTest, MinimalScenarioIsAllDefaults) {
  const Scenario s = LoadScenarioString("name: minimal\n", "min.yaml");
  EXPECT_EQ(s.name, "minimal");
  EXPECT_TRUE(s.faults.empty());
  EXPECT_TRUE(s.expect.empty());
  EXPECT_EQ(test::FieldList::Of(s).size(), [] {
    Scenario named;
    named.name = "minimal";
    return test::FieldList::Of(named).size();
  }());
}

GTEST_TEST(ScenarioReadTest, WrongTypeMessage) {
  const std::string yaml = Named("sensors:\n  trackball:\n    rate_hz: fast\n");
  EXPECT_EQ(LoadError(yaml),
            "bad.yaml:4:14: sensors.trackball.rate_hz: expected a number, got 'fast'");
  EXPECT_THAT(LoadError(Named("trials: many\n")),
              HasSubstr("bad.yaml:2:9: trials: expected an integer, got 'many'"));
  EXPECT_THAT(LoadError(Named("mission:\n  alignment: maybe\n")),
              HasSubstr("bad.yaml:3:14: mission.alignment: expected true or false, got 'maybe'"));
  EXPECT_THAT(LoadError(Named("wall: 3\n")),
              HasSubstr("bad.yaml:2:7: wall: expected a map of keys, got '3'"));
  EXPECT_THAT(LoadError(Named("faults: {type: slip}\n")),
              HasSubstr("bad.yaml:2:9: faults: expected a list, got a map"));
}

GTEST_TEST(ScenarioReadTest, WrongSequenceLengthMessage) {
  EXPECT_EQ(LoadError(Named("wall:\n  position_m: [0, 2, 3]\n")),
            "bad.yaml:3:15: wall.position_m: expected a sequence of 2 numbers, got 3 elements");
  EXPECT_EQ(LoadError(Named("physics: {contact_solimp: 0.9}\n")),
            "bad.yaml:2:27: physics.contact_solimp: expected a sequence of 3 numbers, got '0.9'");
}

GTEST_TEST(ScenarioReadTest, UnknownKeyDidYouMean) {
  EXPECT_EQ(LoadError(Named("sensors:\n  trackball: {rate_hzz: 20}\n")),
            "bad.yaml:3:15: sensors.trackball.rate_hzz: unknown key 'rate_hzz'; did you mean "
            "'rate_hz'?");
  EXPECT_EQ(LoadError(Named("sensor:\n  trackball: {rate_hz: 20}\n")),
            "bad.yaml:2:1: sensor: unknown key 'sensor'; did you mean 'sensors'?");
  EXPECT_EQ(LoadError(Named("Seed: 3\n")),
            "bad.yaml:2:1: Seed: unknown key 'Seed'; did you "
            "mean 'seed'?");
  EXPECT_THAT(LoadError(Named("colour: red\n")),
              HasSubstr("bad.yaml:2:1: colour: unknown key 'colour'; valid keys: name, seed, "));
  EXPECT_EQ(LoadError(Named("faults:\n  - {type: slip, severty: 0.5}\n")),
            "bad.yaml:3:18: faults[0].severty: unknown key 'severty'; did you mean 'severity'?");
  EXPECT_EQ(LoadError(Named("expect:\n  coverage_pct: {mni: 90}\n")),
            "bad.yaml:3:18: expect.coverage_pct.mni: unknown key 'mni'; did you mean 'min'?");
}

GTEST_TEST(ScenarioReadTest, MalformedYaml) {
  EXPECT_EQ(LoadError("name: t\nwall:\n  position_m: [0, 2\n"),
            "bad.yaml:4:1: malformed YAML: end of sequence flow not found");
  EXPECT_EQ(LoadError("name: t\nwall: yaw_deg: 3\n"),
            "bad.yaml:2:14: malformed YAML: illegal map value");
  const ScenarioError e = LoadFailure("name: t\n\tseed: 1\n");
  ASSERT_EQ(e.diagnostics().size(), 1u);
  EXPECT_EQ(e.diagnostics()[0].where.line, 2);
  EXPECT_THAT(e.what(), HasSubstr("malformed YAML"));
}

GTEST_TEST(ScenarioReadTest, MissingName) {
  EXPECT_EQ(LoadError("seed: 3\n"), "bad.yaml:1:1: name: missing required key 'name'");
  EXPECT_EQ(LoadError("# a comment\n\nseed: 3\n"),
            "bad.yaml:3:1: name: missing required key 'name'");
  EXPECT_EQ(LoadError(""), "bad.yaml:1:1: name: missing required key 'name'");
  EXPECT_EQ(LoadError("name: \"\"\n"), "bad.yaml:1:7: name: must not be empty");
  EXPECT_EQ(LoadError("name:\n"), "bad.yaml:1:1: name: expected a string, got an empty value");
}

GTEST_TEST(ScenarioReadTest, TopLevelMustBeAMap) {
  EXPECT_EQ(LoadError("- name: t\n"),
            "bad.yaml:1:1: expected a map of keys at the top level, got a sequence");
  EXPECT_EQ(LoadError("just text\n"),
            "bad.yaml:1:1: expected a map of keys at the top level, got 'just text'");
}

GTEST_TEST(ScenarioReadTest, DuplicateKey) {
  EXPECT_EQ(LoadError("name: a\nseed: 1\nname: b\n"),
            "bad.yaml:3:1: name: duplicate key 'name' (first given at line 1)");
}

GTEST_TEST(ScenarioReadTest, ReportsSeveralErrorsAtOnceInFileOrder) {
  const ScenarioError e = LoadFailure(R"(seed: x
wall:
  yaw_deg: 95
  frction: 0.5
sensors:
  trackball: {rate_hz: 30}
estimator: {median_window: 2}
)");
  EXPECT_THAT(Lines(e),
              ElementsAre("bad.yaml:1:1: name: missing required key 'name'",
                          "bad.yaml:1:7: seed: expected an integer, got 'x'",
                          "bad.yaml:3:12: wall.yaw_deg: must be in [-89, 89], got 95",
                          "bad.yaml:4:3: wall.frction: unknown key 'frction'; did you mean "
                          "'friction'?",
                          HasSubstr("bad.yaml:6:24: sensors.trackball.rate_hz: 30 Hz does not "
                                    "divide the 1000 Hz physics rate"),
                          "bad.yaml:7:28: estimator.median_window: must be an odd number in "
                          "1..9 (1 = off), got 2"));
  // what(): one message per line, the same text
  EXPECT_EQ(std::string(e.what()), [&e] {
    std::string text;
    for (const std::string& line : Lines(e)) text += (text.empty() ? "" : "\n") + line;
    return text;
  }());
  // each diagnostic carries its own position for editors and CI annotations
  EXPECT_EQ(e.diagnostics()[2].where.file, "bad.yaml");
  EXPECT_EQ(e.diagnostics()[2].where.line, 3);
  EXPECT_EQ(e.diagnostics()[2].where.column, 12);
  EXPECT_EQ(e.diagnostics()[2].key_path, "wall.yaw_deg");
}

GTEST_TEST(ScenarioReadTest, NoSemanticEchoOfAFailedKey) {
  // the fault's type fails to read; "missing fault type" would only repeat it
  const ScenarioError e = LoadFailure(Named("faults:\n  - {type: [slip]}\n"));
  EXPECT_THAT(Lines(e),
              ElementsAre("bad.yaml:3:12: faults[0].type: expected a string, got a sequence"));
}

GTEST_TEST(ScenarioReadTest, LoadsFileAndNamesItInErrors) {
  const std::filesystem::path dir = std::filesystem::temp_directory_path() / "tacsim_scn_read";
  std::filesystem::create_directories(dir);
  const std::string good = (dir / "good.yaml").string();
  const std::string bad = (dir / "bad_rate.yaml").string();
  std::ofstream(good) << kDesignExample;
  std::ofstream(bad) << Named("sensors: {trackball: {rate_hz: fast}}\n");
  EXPECT_EQ(LoadScenarioFile(good).name, "set2_line_0deg");
  try {
    LoadScenarioFile(bad);
    ADD_FAILURE() << "expected a ScenarioError";
  } catch (const ScenarioError& e) {
    EXPECT_EQ(std::string(e.what()),
              bad + ":2:32: sensors.trackball.rate_hz: expected a number, got 'fast'");
  }
  std::filesystem::remove_all(dir);
}

GTEST_TEST(ScenarioReadTest, MissingOrUnreadableFileNamesThePath) {
  try {
    LoadScenarioFile("/nonexistent/dir/scenario.yaml");
    ADD_FAILURE() << "expected a ScenarioError";
  } catch (const ScenarioError& e) {
    EXPECT_EQ(std::string(e.what()),
              "/nonexistent/dir/scenario.yaml: cannot open scenario file: No such file or "
              "directory");
  }
  try {
    LoadScenarioFile(std::filesystem::temp_directory_path().string());
    ADD_FAILURE() << "expected a ScenarioError";
  } catch (const ScenarioError& e) {
    EXPECT_THAT(e.what(), HasSubstr(": is a directory, not a scenario file"));
  }
}

GTEST_TEST(ScenarioReadTest, ErrorIsARuntimeError) {
  EXPECT_THROW(LoadScenarioString("seed: 1\n", "x.yaml"), std::runtime_error);
  const ScenarioError e = LoadFailure(kDesignExample + std::string("colour: red\n"));
  EXPECT_EQ(e.diagnostics().size(), 1u);
}

}  // namespace
}  // namespace tacsim
