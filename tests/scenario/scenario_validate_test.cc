// Semantic validation: every rule, reported by key path at the key's file:line:col (or at the
// `--set` override that gave it, or at the bare file name for defaults).

#include "scenario/scenario_validate.h"

#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include "control/flight_controller.h"
#include "control/mission_params.h"
#include "control/mission_rules.h"
#include "estimator/tactile_odometry.h"
#include "faults/fault_injector.h"
#include "scenario/scenario_io.h"
#include "scenario_test_util.h"
#include "sensors/imu_sensor.h"
#include "sensors/mocap_sensor.h"
#include "sensors/trackball_sensor.h"

namespace tacsim {
namespace {

using test::LoadError;
using test::Named;
using ::testing::ElementsAre;
using ::testing::HasSubstr;
using ::testing::IsEmpty;

// problems of the minimal scenario with `overrides`, as messages ("" when it loads)
std::string WithSet(const std::vector<std::string>& overrides) {
  try {
    LoadScenarioString("name: t\n", test::kFile, overrides);
  } catch (const ScenarioError& e) {
    return e.what();
  }
  return "";
}

std::vector<std::string> Problems(const Scenario& scenario) {
  std::vector<std::string> lines;
  for (const Diagnostic& d : ValidateScenario(scenario, KeyLocations("gen.yaml"))) {
    lines.push_back(d.ToString());
  }
  return lines;
}

Scenario Valid() {
  Scenario s;
  s.name = "valid";
  return s;
}

GTEST_TEST(ScenarioValidateTest, DefaultsAreValid) {
  EXPECT_THAT(Problems(Valid()), IsEmpty());
  EXPECT_EQ(WithSet({}), "");
}

// One rulebook (estimator/estimator_rules.cc): whatever the scenario refuses in `estimator:`,
// the onboard estimator refuses with the same words, and the other way round. Before, each had
// rules of its own (median_spike_counts only onboard, the inertial filter's only here).
GTEST_TEST(ScenarioValidateTest, TheEstimatorsRulesAreTheScenariosRules) {
  struct Case {
    const char* override_text;
    void (*set)(estimator::EstimatorParams*);
  };
  const Case cases[] = {
      {"estimator.k_scale=0", [](estimator::EstimatorParams* p) { p->k_scale = 0; }},
      {"estimator.median_window=4", [](estimator::EstimatorParams* p) { p->median_window = 4; }},
      {"estimator.median_spike_counts=-1",
       [](estimator::EstimatorParams* p) { p->median_spike_counts = -1; }},
      {"estimator.counts_per_rev=0", [](estimator::EstimatorParams* p) { p->counts_per_rev = 0; }},
      {"estimator.second_sign_z=2", [](estimator::EstimatorParams* p) { p->second_sign_z = 2; }},
      {"estimator.slip_ratio=1", [](estimator::EstimatorParams* p) { p->slip_ratio = 1; }},
      {"estimator.inertial.hold_s=0",
       [](estimator::EstimatorParams* p) { p->inertial.hold_s = 0; }},
  };
  for (const Case& c : cases) {
    estimator::EstimatorParams params;
    c.set(&params);
    const std::string onboard = estimator::TactileOdometry::ValidateParams(params);
    ASSERT_FALSE(onboard.empty()) << c.override_text << ": the estimator accepts it";
    EXPECT_THAT(WithSet({c.override_text}), HasSubstr("estimator." + onboard))
        << c.override_text << ": the scenario's message is the estimator's";
  }
  // a choice: the estimator names the table, the scenario adds what it is and did-you-mean
  estimator::EstimatorParams fusion;
  fusion.fusion = "dual_bal";
  EXPECT_EQ(estimator::TactileOdometry::ValidateParams(fusion),
            "fusion: unknown value 'dual_bal'; valid values: none, dual_ball");
  EXPECT_THAT(WithSet({"estimator.fusion=dual_bal"}),
              HasSubstr("estimator.fusion: unknown fusion mode 'dual_bal'; valid values: none, "
                        "dual_ball (did you mean 'dual_ball'?)"));
}

// The same for the sensors (sensors/sensor_rules.cc): a sensor built from a scenario's values
// refuses exactly what the scenario validation refuses, with the same words.
template <typename Build>
std::string ConstructorError(Build build) {
  try {
    build();
  } catch (const std::invalid_argument& e) {
    return e.what();
  }
  return "";
}

GTEST_TEST(ScenarioValidateTest, TheSensorsRulesAreTheScenariosRules) {
  sensors::MocapParams mocap;
  mocap.latency_s = -0.01;
  sensors::TrackballParams trackball;
  trackball.scale_factor = 0.0;
  sensors::ImuParams ee_imu;
  ee_imu.gyro_noise_density = -1e-4;
  sensors::ImuParams body_imu;
  body_imu.filter_bias_gain = -0.5;
  const std::pair<std::string, std::string> cases[] = {
      {"sensors.mocap.latency_s=-0.01", ConstructorError([&] {
         sensors::MocapSensor(mocap, sensors::MocapTarget::kBody, 1000, 1);
       })},
      {"sensors.trackball.scale_factor=0",
       ConstructorError([&] { sensors::TrackballSensor(trackball, 0, 1000, 1); })},
      {"sensors.ee_imu.gyro_noise_density=-1e-4", ConstructorError([&] {
         sensors::ImuSensor(ee_imu, sensors::ImuSite::kEndEffector, 1000, 1);
       })},
      {"sensors.body_imu.filter_bias_gain=-0.5",
       ConstructorError([&] { sensors::ImuSensor(body_imu, sensors::ImuSite::kBody, 1000, 1); })},
  };
  for (const auto& [override_text, onboard] : cases) {
    ASSERT_FALSE(onboard.empty()) << override_text << ": the sensor accepts it";
    EXPECT_THAT(WithSet({override_text}), HasSubstr(onboard))
        << override_text << ": the scenario's message is the sensor's";
  }
  EXPECT_EQ(cases[0].second, "sensors.mocap.latency_s: must be >= 0, got -0.01");
}

// The same for the mission and the flight controller (control/mission_rules.cc,
// control/flight_control_rules.cc).
GTEST_TEST(ScenarioValidateTest, TheMissionsRulesAreTheScenariosRules) {
  control::MissionParams approach;
  approach.approach_speed_mps = 0.0;
  control::MissionParams trajectory;
  trajectory.trajectory.speed_mps = -0.1;
  control::MissionParams heading;
  heading.approach_heading = "nominl";
  control::FlightControlParams tilt;
  tilt.max_tilt_deg = 95.0;
  const std::pair<std::string, std::string> cases[] = {
      {"mission.approach_speed_mps=0", control::CheckMissionParams(approach)},
      {"mission.trajectory.speed_mps=-0.1", control::CheckMissionParams(trajectory)},
      {"flight_control.max_tilt_deg=95",
       ConstructorError([&] { control::FlightController(tilt, control::AirframeModel{}); })},
  };
  for (const auto& [override_text, onboard] : cases) {
    ASSERT_FALSE(onboard.empty()) << override_text << ": the onboard code accepts it";
    EXPECT_THAT(WithSet({override_text}), HasSubstr(onboard))
        << override_text << ": the scenario's message is the onboard code's";
  }
  EXPECT_EQ(cases[2].second, "flight_control.max_tilt_deg: must be in (0, 90), got 95");
  EXPECT_EQ(control::CheckMissionParams(heading),
            "mission.approach_heading: unknown value 'nominl'; valid values: nominal, takeoff");
  EXPECT_THAT(WithSet({"mission.approach_heading=nominl"}), HasSubstr("(did you mean 'nominal'?)"));
}

// The same for the fault schedule (faults/fault_rules.cc) and FaultInjector.
GTEST_TEST(ScenarioValidateTest, TheFaultRulesAreTheScenariosRules) {
  faults::FaultSpec drop;
  drop.type = "sample_drop";
  drop.probability = 1.5;
  faults::FaultSpec window;
  window.type = "tick_loss";
  window.start_s = 3.0;
  window.end_s = 2.0;
  const std::string probability = ConstructorError([&] { faults::FaultInjector({drop}, 1000, 1); });
  const std::string order = ConstructorError([&] { faults::FaultInjector({window}, 1000, 1); });
  EXPECT_EQ(probability, "faults[0].probability: must be in [0, 1], got 1.5");
  EXPECT_THAT(LoadError(Named("faults:\n  - {type: sample_drop, probability: 1.5}\n")),
              HasSubstr(probability));
  EXPECT_EQ(order,
            "faults[0].end_s: end_s 2 must be after start_s 3 (or < 0 for the end of the run)");
  EXPECT_THAT(LoadError(Named("faults:\n  - {type: tick_loss, start_s: 3, end_s: 2}\n")),
              HasSubstr(order));
  const std::vector<faults::FaultSpec> many(33, drop);
  EXPECT_THAT(ConstructorError([&] { faults::FaultInjector(many, 1000, 1); }),
              HasSubstr("probability"))
      << "the first broken rule";
  faults::FaultSpec fine;
  fine.type = "sample_drop";
  EXPECT_EQ(ConstructorError(
                [&] { faults::FaultInjector(std::vector<faults::FaultSpec>(33, fine), 1000, 1); }),
            "faults: at most 32 faults, got 33");
}

GTEST_TEST(ScenarioValidateTest, ProblemsOfDefaultsNameOnlyTheFile) {
  Scenario s = Valid();
  s.duration_s = 0.0;
  s.sensors.trackball.rate_hz = 30.0;
  EXPECT_THAT(Problems(s),
              ElementsAre("gen.yaml: duration_s: must be > 0, got 0",
                          HasSubstr("gen.yaml: sensors.trackball.rate_hz: 30 Hz does not divide")));
  // without a KeyLocations the file is "<scenario>"
  EXPECT_EQ(ValidateScenario(s).front().ToString(), "<scenario>: duration_s: must be > 0, got 0");
}

GTEST_TEST(ScenarioValidateTest, RatesMustBePositive) {
  EXPECT_EQ(LoadError(Named("sensors:\n  trackball: {rate_hz: -5}\n")),
            "bad.yaml:3:24: sensors.trackball.rate_hz: must be > 0, got -5");
  EXPECT_EQ(LoadError(Named("sensors:\n  mocap: {rate_hz: 0}\n")),
            "bad.yaml:3:20: sensors.mocap.rate_hz: must be > 0, got 0");
}

GTEST_TEST(ScenarioValidateTest, MocapAt120HzAcceptedButTrackballAt30HzRejected) {
  // mocap is an asynchronous stream (core/time.h AsyncRate): any positive rate
  EXPECT_NO_THROW(LoadScenarioString(Named("sensors:\n  mocap: {rate_hz: 120}\n"), "ok.yaml"));
  EXPECT_NO_THROW(LoadScenarioString(Named("sensors:\n  mocap: {rate_hz: 7.3}\n"), "ok.yaml"));
  EXPECT_EQ(LoadError(Named("sensors:\n  trackball: {rate_hz: 30}\n")),
            "bad.yaml:3:24: sensors.trackball.rate_hz: 30 Hz does not divide the 1000 Hz physics "
            "rate (the period must be a whole number of ticks); nearest valid rates: 25 Hz, 40 Hz");
}

GTEST_TEST(ScenarioValidateTest, EveryPeriodicRateMustDivideThePhysicsRate) {
  for (const std::string path :
       {"sensors.trackball.rate_hz", "sensors.encoders.rate_hz", "sensors.ee_imu.rate_hz",
        "sensors.body_imu.rate_hz", "mission.planner_rate_hz", "flight_control.position_rate_hz",
        "flight_control.attitude_rate_hz"}) {
    SCOPED_TRACE(path);
    EXPECT_THAT(WithSet({path + "=30"}), HasSubstr("--set " + path + "=30: " + path +
                                                   ": 30 Hz does not divide the 1000 "
                                                   "Hz physics rate"));
    EXPECT_EQ(WithSet({path + "=40"}), "");
    EXPECT_THAT(WithSet({path + "=2000"}),
                HasSubstr(path + ": 2000 Hz is faster than the 1000 Hz physics rate"));
  }
  EXPECT_EQ(WithSet({"sensors.mocap.rate_hz=30"}), "");
}

GTEST_TEST(ScenarioValidateTest, PhysicsRateMustDivideOneMillion) {
  EXPECT_EQ(LoadError(Named("physics: {rate_hz: 1024}\n")),
            "bad.yaml:2:20: physics.rate_hz: 1024 Hz does not divide 1000000 (the physics step "
            "must be a whole number of microseconds)");
  EXPECT_THAT(WithSet({"physics.rate_hz=0"}), HasSubstr("physics.rate_hz: must be > 0, got 0"));
  EXPECT_EQ(WithSet({"physics.rate_hz=500"}), "");
  EXPECT_EQ(WithSet({"physics.rate_hz=2000"}), "");
  // at 400 Hz physics the 250 Hz IMUs no longer fit
  // ... shown at the physics rate that made the difference
  EXPECT_THAT(WithSet({"physics.rate_hz=400"}),
              HasSubstr("--set physics.rate_hz=400: sensors.ee_imu.rate_hz: 250 Hz does not "
                        "divide the 400 Hz physics rate"));
}

GTEST_TEST(ScenarioValidateTest, FrictionNonNegative) {
  EXPECT_EQ(LoadError(Named("wall:\n  friction: -0.1\n")),
            "bad.yaml:3:13: wall.friction: must be >= 0, got -0.1");
  EXPECT_EQ(WithSet({"wall.friction=0"}), "");
  EXPECT_THAT(WithSet({"randomize.friction=0.9"}),
              HasSubstr("randomize.friction: the friction jitter 0.9 exceeds wall.friction 0.8"));
}

GTEST_TEST(ScenarioValidateTest, WallYawWithin89Degrees) {
  // (moved aside: at +-89 deg the wall through (0, 2) would pass 3.5 cm from the take-off point)
  EXPECT_EQ(WithSet({"wall.yaw_deg=89", "wall.position_m=[-1, 1]"}), "");
  EXPECT_EQ(WithSet({"wall.yaw_deg=-89", "wall.position_m=[1, 1]"}), "");
  EXPECT_EQ(LoadError(Named("wall: {yaw_deg: 89.5}\n")),
            "bad.yaml:2:17: wall.yaw_deg: must be in [-89, 89], got 89.5");
  EXPECT_THAT(WithSet({"wall.yaw_deg=-90"}), HasSubstr("wall.yaw_deg: must be in [-89, 89]"));
  EXPECT_THAT(WithSet({"wall.yaw_deg=80", "randomize.wall_yaw_deg=10"}),
              HasSubstr("randomize.wall_yaw_deg: wall.yaw_deg 80 +- 10 leaves the range +-89"));
}

GTEST_TEST(ScenarioValidateTest, DurationPositiveAndAtLeastOneTrial) {
  EXPECT_EQ(LoadError(Named("duration_s: 0\n")), "bad.yaml:2:13: duration_s: must be > 0, got 0");
  EXPECT_EQ(LoadError(Named("trials: 0\n")), "bad.yaml:2:9: trials: must be >= 1, got 0");
}

GTEST_TEST(ScenarioValidateTest, MedianWindowOddFrom1To9) {
  for (const int window : {1, 3, 5, 7, 9}) {
    EXPECT_EQ(WithSet({"estimator.median_window=" + std::to_string(window)}), "");
  }
  for (const int window : {-1, 0, 2, 4, 11}) {
    EXPECT_THAT(WithSet({"estimator.median_window=" + std::to_string(window)}),
                HasSubstr("estimator.median_window: must be an odd number in 1..9 (1 = off), "
                          "got " +
                          std::to_string(window)));
  }
}

GTEST_TEST(ScenarioValidateTest, TrajectoryTypeListsValidValues) {
  EXPECT_EQ(LoadError(Named("mission: {trajectory: {type: lines}}\n")),
            "bad.yaml:2:30: mission.trajectory.type: unknown trajectory type 'lines'; valid "
            "values: line, sine, circle, rectangle (did you mean 'line'?)");
  for (const std::string type : {"line", "sine", "circle", "rectangle"}) {
    EXPECT_EQ(WithSet({"mission.trajectory.type=" + type}), "") << type;
  }
}

GTEST_TEST(ScenarioValidateTest, MocapTimeoutMustExceedLatencyPlusOnePeriod) {
  EXPECT_EQ(WithSet({"flight_control.mocap_timeout_s=0.5"}), "") << "the default";
  EXPECT_EQ(WithSet({"sensors.mocap.rate_hz=4", "flight_control.mocap_timeout_s=0.3"}), "")
      << "0.25 s between poses, 0.3 s timeout";
  EXPECT_THAT(WithSet({"sensors.mocap.rate_hz=2", "flight_control.mocap_timeout_s=0.5"}),
              ::testing::HasSubstr("flight_control.mocap_timeout_s: flight_control.mocap_timeout_s "
                                   "0.5 s must exceed the motion capture's latency plus one "
                                   "period (0.5 s)"));
  EXPECT_THAT(WithSet({"sensors.mocap.latency_s=0.6"}),
              ::testing::HasSubstr("sensors.mocap.latency_s: flight_control.mocap_timeout_s 0.5 "
                                   "s must exceed the motion capture's latency plus one period "
                                   "(0.6083333333333333 s)"));
}

GTEST_TEST(ScenarioValidateTest, FaultTypeListsValidValues) {
  EXPECT_EQ(LoadError(Named("faults:\n  - {type: slipp}\n")),
            "bad.yaml:3:12: faults[0].type: unknown fault type 'slipp'; valid values: slip, "
            "tick_loss, sample_drop, encoder_read_failure, contact_loss, sensor_bias, "
            "mocap_dropout (did you "
            "mean 'slip'?)");
  // a fault without a type is shown at the fault
  EXPECT_EQ(LoadError(Named("faults:\n  - {type: slip}\n  - {probability: 0.1}\n")),
            "bad.yaml:4:5: faults[1].type: missing fault type; valid values: slip, tick_loss, "
            "sample_drop, encoder_read_failure, contact_loss, sensor_bias, mocap_dropout");
  for (const std::string type : {"slip", "tick_loss", "sample_drop", "encoder_read_failure",
                                 "contact_loss", "sensor_bias", "mocap_dropout"}) {
    EXPECT_EQ(WithSet({"faults=[{type: " + type + "}]"}), "") << type;
  }
}

GTEST_TEST(ScenarioValidateTest, SlipBallListsValidValues) {
  EXPECT_EQ(LoadError(Named("faults:\n  - {type: slip, ball: x31}\n")),
            "bad.yaml:3:24: faults[0].ball: unknown fault ball 'x31'; valid values: x19, x13, "
            "both (did you mean 'x13'?)");
  for (const std::string ball : {"x19", "x13", "both"}) {
    EXPECT_EQ(WithSet({"faults=[{type: slip, ball: " + ball + "}]"}), "") << ball;
  }
}

GTEST_TEST(ScenarioValidateTest, ProbabilityAndSeverityInUnitInterval) {
  const ScenarioError e = test::LoadFailure(
      Named("faults:\n  - {type: tick_loss, probability: 1.5}\n  - {type: slip, severity: "
            "-0.1}\n"));
  ASSERT_EQ(e.diagnostics().size(), 2u);
  EXPECT_EQ(e.diagnostics()[0].ToString(),
            "bad.yaml:3:36: faults[0].probability: must be in [0, 1], got 1.5");
  EXPECT_EQ(e.diagnostics()[1].ToString(),
            "bad.yaml:4:28: faults[1].severity: must be in [0, 1], got -0.1");
  EXPECT_EQ(WithSet({"faults=[{type: slip, probability: 0, severity: 1}]"}), "");
}

GTEST_TEST(ScenarioValidateTest, FaultWindowEndsAfterItStarts) {
  EXPECT_THAT(WithSet({"faults=[{type: slip, start_s: 5, end_s: 3}]"}),
              HasSubstr("faults[0].end_s: end_s 3 must be after start_s 5 (or < 0 for the end "
                        "of the run)"));
  EXPECT_EQ(WithSet({"faults=[{type: slip, start_s: 5, end_s: -1}]"}), "");
}

GTEST_TEST(ScenarioValidateTest, WallMustClearTheStartPosition) {
  EXPECT_EQ(LoadError(Named("wall:\n  position_m: [0, 0.5]\n")),
            "bad.yaml:3:15: wall.position_m: the take-off point (0, 0) is 0.5 m from the wall "
            "plane (wall.position_m (0, 0.5), wall.yaw_deg 0); it must be on the UAV's side with "
            "at least 0.8 m clearance");
  EXPECT_EQ(WithSet({"wall.position_m=[0, 0.8]"}), "");
  EXPECT_THAT(WithSet({"wall.position_m=[0, -2]"}),
              HasSubstr("is behind the wall plane, 2 m on the far side"));
  // the take-off point's own key when the file (or an override) gives it
  EXPECT_THAT(WithSet({"vehicle.start_position_m=[0, 1.5, 0]"}),
              HasSubstr("--set vehicle.start_position_m=[0, 1.5, 0]: vehicle.start_position_m: "
                        "the take-off point (0, 1.5) is 0.5 m from the wall plane"));
}

GTEST_TEST(ScenarioValidateTest, WallNormalFollowsYaw) {
  // n = Rz(yaw) * (0, -1): at +45 deg the wall through (1, 1) passes through the origin, the one
  // through (-1, 1) is 1.41 m away; mirrored at -45 deg
  EXPECT_THAT(WithSet({"wall.yaw_deg=45", "wall.position_m=[1, 1]"}),
              HasSubstr("is 0 m from the wall plane"));
  EXPECT_EQ(WithSet({"wall.yaw_deg=45", "wall.position_m=[-1, 1]"}), "");
  EXPECT_EQ(WithSet({"wall.yaw_deg=-45", "wall.position_m=[1, 1]"}), "");
  EXPECT_THAT(WithSet({"wall.yaw_deg=-45", "wall.position_m=[-1, 1]"}),
              HasSubstr("is 0 m from the wall plane"));
}

GTEST_TEST(ScenarioValidateTest, TrajectoryMustStayOnTheWall) {
  // 6 m x 4 m wall, contact 1.65 m up in front of the wall's centre
  EXPECT_EQ(WithSet({"mission.trajectory.length_m=2.9"}), "");
  EXPECT_EQ(LoadError(Named("mission:\n  trajectory: {type: line, length_m: 4}\n")),
            "bad.yaml:3:38: mission.trajectory.length_m: the line path leaves the wall: starting "
            "at the contact point (x 0 m, z 1.65 m) it spans x [0, 4] m and z [1.65, 1.65] m, "
            "but the wall spans x [-3, 3] m and z [0, 4] m (wall.width_m, wall.height_m; x along "
            "the wall from wall.position_m, to the left)");
  EXPECT_EQ(WithSet({"mission.trajectory.direction_deg=180", "mission.trajectory.length_m=2.9"}),
            "");
  EXPECT_THAT(WithSet({"mission.trajectory.direction_deg=90", "mission.trajectory.length_m=3"}),
              HasSubstr("mission.trajectory.length_m: the line path leaves the wall"));
  EXPECT_THAT(WithSet({"mission.trajectory={type: circle, radius_m: 1}"}),
              HasSubstr("mission.trajectory.radius_m: the circle path leaves the wall"));
  EXPECT_THAT(WithSet({"mission.trajectory={type: sine, amplitude_m: 2.5}"}),
              HasSubstr("mission.trajectory.amplitude_m: the sine path leaves the wall"));
  EXPECT_THAT(WithSet({"mission.trajectory={type: rectangle, height_m: 2.5}"}),
              HasSubstr("mission.trajectory.height_m: the rectangle path leaves the wall"));
  // a narrower wall is reported at the key that made the difference
  EXPECT_THAT(WithSet({"wall.width_m=1.5"}),
              HasSubstr("--set wall.width_m=1.5: wall.width_m: the line path leaves the wall"));
  EXPECT_THAT(WithSet({"mission.takeoff_altitude_m=5"}),
              HasSubstr("mission.takeoff_altitude_m: the UAV would miss the wall: it meets the "
                        "wall plane at x 0 m, z 5 m"));
}

GTEST_TEST(ScenarioValidateTest, DistanceSetpointInsideTheStroke) {
  EXPECT_THAT(WithSet({"mission.d_setpoint_m=0.01"}),
              HasSubstr("mission.d_setpoint_m: must be in [-end_effector.stroke_m, 0] = [-0.05, "
                        "0] (d <= 0 in compression), got 0.01"));
}

GTEST_TEST(ScenarioValidateTest, ExpectBands) {
  EXPECT_EQ(LoadError(Named("expect:\n  coverage_pct: {min: 90, max: 80}\n")),
            "bad.yaml:3:32: expect.coverage_pct.max: max 80 is below min 90");
  EXPECT_EQ(LoadError(Named("expect:\n  coverage_pct: {}\n")),
            "bad.yaml:3:17: expect.coverage_pct: empty band: give min, max or band");
  EXPECT_THAT(WithSet({"expect.on_track_pct.band=-1"}),
              HasSubstr("expect.on_track_pct.band: must be >= 0, got -1"));
}

GTEST_TEST(ScenarioValidateTest, ExpectBatchBands) {
  // the pooled bands take the per-run grammar, on pooled statistics only
  EXPECT_EQ(LoadError(Named("expect_batch:\n  on_track_pct@0.1.p50: {min: 1, max: 0.5}\n")),
            "bad.yaml:3:39: expect_batch.on_track_pct@0.1.p50.max: max 0.5 is below min 1");
  EXPECT_EQ(LoadError(Named("expect_batch:\n  coverage_pct: {}\n")),
            "bad.yaml:3:17: expect_batch.coverage_pct: empty band: give min, max or band");
  EXPECT_THAT(WithSet({"expect_batch={yaw_error_deg_n: {min: 1}}"}),
              HasSubstr("expect_batch.yaw_error_deg_n: unknown metric 'yaw_error_deg_n'"));
  EXPECT_THAT(WithSet({"expect_batch={mission_outcome: {equals: completed}}"}),
              HasSubstr("expect_batch.mission_outcome: unknown metric 'mission_outcome'"));
  EXPECT_THAT(WithSet({"expect_batch={on_track_pct@0.1.p50: {band: 1, equals: completed}}"}),
              HasSubstr("expect_batch.on_track_pct@0.1.p50.equals: only mission_outcome takes "
                        "equals"));
  EXPECT_EQ(WithSet({"expect_batch={on_track_pct@0.1.p50: {band: 1}, runs_scored: {min: 2}, "
                     "physical_truth.off_track_pct: {band: 2, min_length_m: 0.1}}"}),
            "");
}

GTEST_TEST(ScenarioValidateTest, NameAndPaperSet) {
  EXPECT_THAT(WithSet({"name=a/b"}), HasSubstr("name: must not contain '/'"));
  EXPECT_EQ(WithSet({"paper_set=set3"}), "");
  EXPECT_THAT(WithSet({"paper_set=set6"}),
              HasSubstr("paper_set: unknown paper set 'set6'; valid values: set1, set2, set3, "
                        "set4, set5"));
}

GTEST_TEST(ScenarioValidateTest, PhysicalParametersPositive) {
  EXPECT_THAT(WithSet({"vehicle.mass_kg=0"}), HasSubstr("vehicle.mass_kg: must be > 0, got 0"));
  EXPECT_THAT(WithSet({"vehicle.inertia_kgm2=[0.02, -1, 0.04]"}),
              HasSubstr("vehicle.inertia_kgm2[1]: must be > 0, got -1"));
  EXPECT_THAT(WithSet({"sensors.trackball.counts_per_rev=0"}),
              HasSubstr("sensors.trackball.counts_per_rev: must be > 0, got 0"));
  EXPECT_THAT(WithSet({"estimator.k_scale=-1e-3"}),
              HasSubstr("estimator.k_scale: must be > 0, got -0.001"));
}

}  // namespace
}  // namespace tacsim
