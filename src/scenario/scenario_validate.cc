#include "scenario/scenario_validate.h"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <optional>
#include <string>
#include <utility>

#include "control/flight_control_rules.h"
#include "control/mission_rules.h"
#include "control/trajectory.h"
#include "core/param_rules.h"
#include "core/time.h"
#include "estimator/estimator_rules.h"
#include "faults/fault_rules.h"
#include "metrics/batch_expect_check.h"
#include "metrics/expect_check.h"
#include "scenario/did_you_mean.h"
#include "scenario/scenario_geometry.h"
#include "scenario/scenario_keys.h"
#include "scenario/yaml_format.h"
#include "sensors/sensor_rules.h"

namespace tacsim {
namespace {

std::string Num(double value) { return FormatNumber(value); }

// computed lengths: 6 significant digits, round-off around zero shown as 0
std::string Approx(double value) {
  if (std::abs(value) < 1e-9) return "0";
  char buffer[32];
  std::snprintf(buffer, sizeof(buffer), "%.6g", value);
  return buffer;
}

// "faults[2].ball" -> "faults[].ball": the key path as ChoiceKeys() lists it
std::string ListPathOf(const std::string& key_path) {
  std::string path;
  for (size_t i = 0; i < key_path.size(); ++i) {
    path += key_path[i];
    if (key_path[i] != '[') continue;
    while (i + 1 < key_path.size() && key_path[i + 1] != ']') ++i;
  }
  return path;
}

// Collects problems attributed to key paths.
class Checker {
 public:
  Checker(const KeyLocations& locations, std::vector<Diagnostic>* out)
      : locations_(locations), out_(out) {}

  // reports at the first of `key_paths` that came from the file (else at the first one, with no
  // position), so the key path and the position always agree
  void Error(std::initializer_list<std::string> key_paths, std::string message) {
    for (const std::string& path : key_paths) {
      if (const SourceLocation* where = locations_.Find(path)) {
        out_->push_back(Diagnostic{*where, path, std::move(message)});
        return;
      }
    }
    const std::string& first = *key_paths.begin();
    out_->push_back(Diagnostic{locations_.LocationOf(first), first, std::move(message)});
  }

  void Error(const std::string& key_path, std::string message) {
    Error({key_path}, std::move(message));
  }

  // a problem of `key_path` shown at `near_path` when the key itself is not in the file (the
  // missing `type` of a fault is shown at that fault)
  void ErrorNear(const std::string& key_path, const std::string& near_path, std::string message) {
    ErrorNear(key_path, std::vector<std::string>{near_path}, std::move(message));
  }

  // the same with several places to try, in order
  void ErrorNear(const std::string& key_path, const std::vector<std::string>& near_paths,
                 std::string message) {
    const SourceLocation* where = locations_.Find(key_path);
    for (size_t i = 0; where == nullptr && i < near_paths.size(); ++i) {
      where = locations_.Find(near_paths[i]);
    }
    out_->push_back(Diagnostic{where != nullptr ? *where : locations_.LocationOf(key_path),
                               key_path, std::move(message)});
  }

  void Positive(const std::string& key_path, double value) {
    if (!(value > 0.0)) Error(key_path, "must be > 0, got " + Num(value));
  }

  void NonNegative(const std::string& key_path, double value) {
    if (!(value >= 0.0)) Error(key_path, "must be >= 0, got " + Num(value));
  }

  void InRange(const std::string& key_path, double value, double min, double max) {
    if (!(value >= min && value <= max)) {
      Error(key_path, "must be in [" + Num(min) + ", " + Num(max) + "], got " + Num(value));
    }
  }

  void Probability(const std::string& key_path, double value) { InRange(key_path, value, 0, 1); }

  // a periodic task of the tick clock: positive and a whole number of physics ticks
  void Rate(const std::string& key_path, double rate_hz, int physics_rate_hz, bool physics_ok) {
    if (!(rate_hz > 0.0)) {
      Error(key_path, "must be > 0, got " + Num(rate_hz));
      return;
    }
    if (!physics_ok) return;
    // a rate that is not in the file may fail because of the physics rate that is
    if (rate_hz > physics_rate_hz) {
      ErrorNear(key_path, "physics.rate_hz",
                Num(rate_hz) + " Hz is faster than the " + std::to_string(physics_rate_hz) +
                    " Hz physics rate (physics.rate_hz)");
      return;
    }
    if (PeriodTicks(rate_hz, physics_rate_hz) == 0) {
      ErrorNear(key_path, "physics.rate_hz",
                Num(rate_hz) + " Hz does not divide the " + std::to_string(physics_rate_hz) +
                    " Hz physics rate (the period must be a whole number of ticks); " +
                    NearestRates(rate_hz, physics_rate_hz));
    }
  }

  // a string that must be a name of `choice`'s table (key_path: where it is, e.g. faults[2].type)
  void OneOf(const std::string& key_path, const std::string& value, const ChoiceKey& choice) {
    const std::vector<std::string>& valid = choice.names;
    if (std::find(valid.begin(), valid.end(), value) != valid.end()) return;
    std::string message = "unknown " + std::string(choice.what) + " '" + value +
                          "'; valid values: " + JoinWords(valid);
    const std::string suggestion = ClosestMatch(value, valid);
    if (!suggestion.empty()) message += " (did you mean '" + suggestion + "'?)";
    Error(key_path, std::move(message));
  }

  // a key of ChoiceKeys() at its own path
  void OneOf(const char* key_path, const std::string& value) {
    OneOf(key_path, value, ChoiceKeyOf(key_path));
  }

  // the broken rules of a parameter struct's rulebook (core/param_rules.h); a value outside a
  // name table gets the validation's own message with its did-you-mean
  void Report(const RuleCheck& rules) {
    for (const RuleViolation& v : rules.violations()) {
      if (v.choices.empty()) {
        ErrorNear(v.key, v.shown_at, v.message);
      } else {
        OneOf(v.key, v.value, ChoiceKeyOf(ListPathOf(v.key)));
      }
    }
  }

 private:
  // the closest whole-hertz rates below and above `rate_hz` whose period is whole ticks
  static std::string NearestRates(double rate_hz, int physics_rate_hz) {
    int below = 0;
    int above = 0;
    for (int ticks = 1; ticks <= physics_rate_hz; ++ticks) {
      if (physics_rate_hz % ticks != 0) continue;
      const int candidate = physics_rate_hz / ticks;
      if (candidate < rate_hz && candidate > below) below = candidate;
      if (candidate > rate_hz && (above == 0 || candidate < above)) above = candidate;
    }
    std::string text = "nearest valid rates:";
    if (below > 0) text += " " + std::to_string(below) + " Hz";
    if (below > 0 && above > 0) text += ",";
    if (above > 0) text += " " + std::to_string(above) + " Hz";
    return text;
  }

  const KeyLocations& locations_;
  std::vector<Diagnostic>* out_;
};

void CheckTopLevel(const Scenario& s, Checker* c) {
  if (s.name.empty()) {
    c->Error("name", "must not be empty");
  } else if (s.name.find_first_of("/\\") != std::string::npos) {
    c->Error("name",
             "must not contain '/' or '\\' (it names the run folder), got '" + s.name + "'");
  }
  c->Positive("duration_s", s.duration_s);
  if (s.trials < 1) c->Error("trials", "must be >= 1, got " + std::to_string(s.trials));
  if (!s.paper_set.empty()) c->OneOf("paper_set", s.paper_set);
}

// returns whether the physics rate is usable for the divisibility checks
bool CheckPhysics(const sim::PhysicsParams& physics, Checker* c) {
  bool ok = true;
  if (physics.rate_hz <= 0) {
    c->Error("physics.rate_hz", "must be > 0, got " + std::to_string(physics.rate_hz));
    ok = false;
  } else if (1000000 % physics.rate_hz != 0) {
    c->Error("physics.rate_hz", std::to_string(physics.rate_hz) +
                                    " Hz does not divide 1000000 (the physics step must be a "
                                    "whole number of microseconds)");
    ok = false;
  }
  c->Positive("physics.contact_solref_steps", physics.contact_solref_steps);
  return ok;
}

void CheckRates(const Scenario& s, bool physics_ok, Checker* c) {
  const int physics_hz = s.physics.rate_hz;
  c->Rate("sensors.trackball.rate_hz", s.sensors.trackball.rate_hz, physics_hz, physics_ok);
  c->Rate("sensors.encoders.rate_hz", s.sensors.encoders.rate_hz, physics_hz, physics_ok);
  c->Rate("sensors.ee_imu.rate_hz", s.sensors.ee_imu.rate_hz, physics_hz, physics_ok);
  c->Rate("sensors.body_imu.rate_hz", s.sensors.body_imu.rate_hz, physics_hz, physics_ok);
  c->Rate("mission.planner_rate_hz", s.mission.planner_rate_hz, physics_hz, physics_ok);
  c->Rate("flight_control.position_rate_hz", s.flight_control.position_rate_hz, physics_hz,
          physics_ok);
  c->Rate("flight_control.attitude_rate_hz", s.flight_control.attitude_rate_hz, physics_hz,
          physics_ok);
  // the asynchronous streams' and sensor-internal rates: in the sensors' rules (CheckSensors)
}

// a few core physical parameters only: this file names fields of other folders' params
// structs, so every extra check is a compile-time coupling to their field names
void CheckVehicle(const Scenario& s, Checker* c) {
  const sim::VehicleParams& v = s.vehicle;
  c->Positive("vehicle.mass_kg", v.mass_kg);
  for (size_t i = 0; i < v.inertia_kgm2.size(); ++i) {
    c->Positive("vehicle.inertia_kgm2[" + std::to_string(i) + "]", v.inertia_kgm2[i]);
  }
  c->Positive("vehicle.rotor_max_thrust_n", v.rotor_max_thrust_n);
  c->Positive("end_effector.spring_stiffness_npm", s.end_effector.spring_stiffness_npm);
  c->Positive("end_effector.stroke_m", s.end_effector.stroke_m);
  c->OneOf("end_effector.ball_bearing_model", s.end_effector.ball_bearing_model);
  c->Positive("end_effector.ball_bearing_smoothing_radps",
              s.end_effector.ball_bearing_smoothing_radps);
}

void CheckWall(const Scenario& s, Checker* c) {
  const sim::WallParams& wall = s.wall;
  c->NonNegative("wall.friction", wall.friction);
  c->InRange("wall.yaw_deg", wall.yaw_deg, -kMaxWallYaw_deg, kMaxWallYaw_deg);
  c->Positive("wall.width_m", wall.width_m);
  c->Positive("wall.height_m", wall.height_m);

  const RandomizeParams& r = s.randomize;
  c->NonNegative("randomize.wall_yaw_deg", r.wall_yaw_deg);
  c->NonNegative("randomize.initial_yaw_deg", r.initial_yaw_deg);
  c->NonNegative("randomize.friction", r.friction);
  if (std::abs(wall.yaw_deg) <= kMaxWallYaw_deg && r.wall_yaw_deg >= 0.0 &&
      std::abs(wall.yaw_deg) + r.wall_yaw_deg > kMaxWallYaw_deg) {
    c->Error({"randomize.wall_yaw_deg", "wall.yaw_deg"},
             "wall.yaw_deg " + Num(wall.yaw_deg) + " +- " + Num(r.wall_yaw_deg) +
                 " leaves the range +-" + Num(kMaxWallYaw_deg) + " deg");
  }
  if (wall.friction >= 0.0 && r.friction > wall.friction) {
    c->Error({"randomize.friction", "wall.friction"},
             "the friction jitter " + Num(r.friction) + " exceeds wall.friction " +
                 Num(wall.friction) + " (the friction would become negative)");
  }
}

// the sensors' own rulebook (sensors/sensor_rules.cc)
void CheckSensors(const sensors::SensorParams& sensors, Checker* c) {
  RuleCheck rules("sensors.");
  sensors::CheckRules(sensors, &rules);
  c->Report(rules);
}

// the estimator's own rulebook (estimator/estimator_rules.cc), each broken rule at its key
void CheckEstimator(const estimator::EstimatorParams& e, Checker* c) {
  RuleCheck rules("estimator.");
  estimator::CheckRules(e, &rules);
  c->Report(rules);
}

// the mission's and the flight controller's own rulebooks (control/mission_rules.cc,
// control/flight_control_rules.cc), and the rules that tie them to other sections
void CheckMission(const Scenario& s, Checker* c) {
  const control::MissionParams& m = s.mission;
  RuleCheck mission("mission.");
  control::CheckRules(m, &mission, s.end_effector.stroke_m);  // d_setpoint_m within the stroke
  c->Report(mission);

  const control::FlightControlParams& f = s.flight_control;
  RuleCheck flight("flight_control.");
  control::CheckRules(f, &flight);
  c->Report(flight);
  // the age of the newest pose reaches latency + one period in nominal flight: a shorter timeout
  // would end every flight
  const double mocap_gap_s = s.sensors.mocap.latency_s + 1.0 / s.sensors.mocap.rate_hz;
  if (f.mocap_timeout_s > 0.0 && s.sensors.mocap.rate_hz > 0.0 &&
      f.mocap_timeout_s <= mocap_gap_s) {
    c->Error({"flight_control.mocap_timeout_s", "sensors.mocap.latency_s", "sensors.mocap.rate_hz"},
             "flight_control.mocap_timeout_s " + Num(f.mocap_timeout_s) +
                 " s must exceed the motion capture's latency plus one period (" +
                 Num(mocap_gap_s) + " s): every flight would lose its feedback");
  }
}

// the fault schedule's own rulebook (faults/fault_rules.cc)
void CheckFaults(const Scenario& s, Checker* c) {
  RuleCheck rules("faults");
  faults::CheckRules(s.faults, &rules);
  c->Report(rules);
}

// min/max/band/min_length_m of one band (both blocks)
void CheckBandBounds(const std::string& prefix, const ExpectBand& band, Checker* c) {
  if (!band.equals.empty()) {
    c->Error(prefix + ".equals", "only mission_outcome takes equals");
  }
  if (band.min_length_m && !(*band.min_length_m > 0.0)) {
    c->Error(prefix + ".min_length_m", "must be > 0, got " + Num(*band.min_length_m));
  }
  if (!band.min && !band.max && !band.band) {
    c->Error(prefix, "empty band: give min, max or band");
  }
  if (band.min && band.max && *band.min > *band.max) {
    c->Error({prefix + ".max", prefix + ".min", prefix},
             "max " + Num(*band.max) + " is below min " + Num(*band.min));
  }
  if (band.band && !(*band.band >= 0.0)) {
    c->Error(prefix + ".band", "must be >= 0, got " + Num(*band.band));
  }
}

std::string UnknownMetricMessage(const std::string& metric, const std::vector<std::string>& names) {
  std::string message = "unknown metric '" + metric + "'; valid: " + JoinWords(names) +
                        " (distributions also as NAME@LENGTH, NAME.pXX, NAME@LENGTH.pXX)";
  const std::string suggestion = ClosestMatch(metric, names);
  if (!suggestion.empty()) message += " (did you mean '" + suggestion + "'?)";
  return message;
}

void CheckExpect(const Scenario& s, Checker* c) {
  for (const auto& [metric, band] : s.expect) {
    const std::string prefix = "expect." + metric;
    if (!metrics::IsKnownExpectMetric(metric)) {
      c->Error(prefix, UnknownMetricMessage(metric, metrics::ExpectMetricNames()));
      continue;
    }
    if (metric == metrics::kMissionOutcomeMetric) {
      const std::vector<std::string>& names = metrics::MissionOutcomeNames();
      if (std::find(names.begin(), names.end(), band.equals) == names.end()) {
        std::string message =
            "unknown mission outcome '" + band.equals + "'; valid: " + JoinWords(names);
        const std::string suggestion = ClosestMatch(band.equals, names);
        if (!suggestion.empty()) message += " (did you mean '" + suggestion + "'?)";
        c->Error(prefix + ".equals", std::move(message));
      }
      if (band.min || band.max || band.band || band.min_length_m) {
        c->Error(prefix, "takes an outcome name, not min/max/band");
      }
      continue;
    }
    CheckBandBounds(prefix, band, c);
  }
  // pooled bands: the same grammar on the batch's pooled statistics (metrics/batch_expect_check.h)
  for (const auto& [metric, band] : s.expect_batch) {
    const std::string prefix = "expect_batch." + metric;
    if (!metrics::IsKnownBatchExpectMetric(metric)) {
      c->Error(prefix, UnknownMetricMessage(metric, metrics::BatchExpectMetricNames()));
      continue;
    }
    CheckBandBounds(prefix, band, c);
  }
}

// the trajectory key that sets the path's extent (where a path that leaves the wall is shown)
std::string TrajectorySizeKey(control::TrajectoryType type, bool leaves_vertically) {
  if (type == control::TrajectoryType::kCircle) return "mission.trajectory.radius_m";
  if (type == control::TrajectoryType::kSine && leaves_vertically)
    return "mission.trajectory.amplitude_m";
  if (type == control::TrajectoryType::kRectangle && leaves_vertically)
    return "mission.trajectory.height_m";
  return "mission.trajectory.length_m";
}

// the take-off point on the UAV's side of the wall, and the path on the wall
void CheckWorldSetup(const Scenario& s, Checker* c) {
  const sim::WallParams& wall = s.wall;
  if (!(std::abs(wall.yaw_deg) <= kMaxWallYaw_deg)) return;
  const double clearance_m = StartClearance_m(s);
  if (!(clearance_m >= kMinStartClearance_m)) {
    const auto& p = s.vehicle.start_position_m;
    const std::string where = clearance_m < -1e-9 ? "behind the wall plane, " +
                                                        Approx(-clearance_m) + " m on the far side"
                                                  : Approx(clearance_m) + " m from the wall plane";
    c->Error({"vehicle.start_position_m", "wall.position_m", "wall.yaw_deg"},
             "the take-off point (" + Num(p[0]) + ", " + Num(p[1]) + ") is " + where +
                 " (wall.position_m (" + Num(wall.position_m[0]) + ", " + Num(wall.position_m[1]) +
                 "), wall.yaw_deg " + Num(wall.yaw_deg) +
                 "); it must be on the UAV's side with at least " + Num(kMinStartClearance_m) +
                 " m clearance");
    return;
  }
  if (!(wall.width_m > 0.0 && wall.height_m > 0.0)) return;

  // the wall in its own plane: x in [-width/2, width/2] around wall.position_m, z in [0, height]
  const double half_width_m = 0.5 * wall.width_m;
  const double contact_x_m = ContactOffsetAlongWall_m(s);
  const double contact_z_m = s.mission.takeoff_altitude_m;
  constexpr double kSlack_m = 1e-9;
  const std::string wall_span = "the wall spans x [" + Approx(-half_width_m) + ", " +
                                Approx(half_width_m) + "] m and z [0, " + Num(wall.height_m) +
                                "] m (wall.width_m, wall.height_m; x along the wall from "
                                "wall.position_m, to the left)";
  if (std::abs(contact_x_m) > half_width_m + kSlack_m || contact_z_m < -kSlack_m ||
      contact_z_m > wall.height_m + kSlack_m) {
    c->Error({"mission.takeoff_altitude_m", "vehicle.start_position_m", "wall.position_m",
              "wall.width_m", "wall.height_m"},
             "the UAV would miss the wall: it meets the wall plane at x " + Approx(contact_x_m) +
                 " m, z " + Approx(contact_z_m) + " m, but " + wall_span);
    return;
  }

  const control::TrajectoryParams& t = s.mission.trajectory;
  const std::optional<control::TrajectoryType> type = control::ParseTrajectoryType(t.type);
  if (!type) return;
  const PathExtent path = TrajectoryExtent(t);
  const double x_min = contact_x_m + path.x_min_m;
  const double x_max = contact_x_m + path.x_max_m;
  const double z_min = contact_z_m + path.z_min_m;
  const double z_max = contact_z_m + path.z_max_m;
  if (x_min < -half_width_m - kSlack_m || x_max > half_width_m + kSlack_m || z_min < -kSlack_m ||
      z_max > wall.height_m + kSlack_m) {
    const bool leaves_vertically = z_min < 0.0 || z_max > wall.height_m;
    const std::string size_key = TrajectorySizeKey(*type, leaves_vertically);
    c->Error({size_key, "mission.trajectory.type", "mission.trajectory", "wall.width_m",
              "wall.height_m", "mission.takeoff_altitude_m"},
             "the " + t.type + " path leaves the wall: starting at the contact point (x " +
                 Approx(contact_x_m) + " m, z " + Approx(contact_z_m) + " m) it spans x [" +
                 Approx(x_min) + ", " + Approx(x_max) + "] m and z [" + Approx(z_min) + ", " +
                 Approx(z_max) + "] m, but " + wall_span);
  }
}

}  // namespace

std::vector<Diagnostic> ValidateScenario(const Scenario& scenario, const KeyLocations& locations) {
  std::vector<Diagnostic> diagnostics;
  Checker checker(locations, &diagnostics);
  CheckTopLevel(scenario, &checker);
  const bool physics_ok = CheckPhysics(scenario.physics, &checker);
  CheckRates(scenario, physics_ok, &checker);
  CheckVehicle(scenario, &checker);
  CheckWall(scenario, &checker);
  CheckSensors(scenario.sensors, &checker);
  CheckEstimator(scenario.estimator, &checker);
  CheckMission(scenario, &checker);
  CheckFaults(scenario, &checker);
  CheckExpect(scenario, &checker);
  CheckWorldSetup(scenario, &checker);
  return diagnostics;
}

}  // namespace tacsim
