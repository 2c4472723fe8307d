#pragma once
// The scenario: one YAML file, every key with a documented default except `name`
// (docs/scenarios.md, "Scenario file"). Plain data; src/scenario/scenario_io reads and writes it.
// The fields are documented by their Visit strings (`tacsim keys`).

#include <map>
#include <optional>
#include <string>
#include <vector>

#include "control/flight_control_params.h"
#include "control/mission_params.h"
#include "estimator/estimator_params.h"
#include "faults/fault_spec.h"
#include "scenario/model_params.h"
#include "sensors/sensor_params.h"

namespace tacsim {

struct RandomizeParams {
  double wall_yaw_deg = 0.0;
  double initial_yaw_deg = 0.0;
  double friction = 0.0;
  double hinge_rest_deg = 0.0;

  template <typename A>
  void Serialize(A* a) {
    a->Visit("wall_yaw_deg", &wall_yaw_deg, "+- uniform jitter of wall.yaw_deg [deg]");
    a->Visit("initial_yaw_deg", &initial_yaw_deg,
             "+- uniform jitter of the take-off heading [deg]");
    a->Visit("friction", &friction, "+- uniform jitter of wall.friction");
    a->Visit(
        "hinge_rest_deg", &hinge_rest_deg,
        "+- uniform jitter of the revolute EE joint's rest angle on the ground; the encoder "
        "is zeroed there at take-off, so it is a constant theta offset (and yaw error) for the "
        "whole flight [deg]");
  }
};

/// A regression band on one metric: min/max bounds, or a symmetric +-band.
struct ExpectBand {
  std::optional<double> min;
  std::optional<double> max;
  std::optional<double> band;
  std::optional<double> min_length_m;
  std::string equals;

  template <typename A>
  void Serialize(A* a) {
    a->Visit("min", &min, "lower bound");
    a->Visit("max", &max, "upper bound");
    a->Visit("band", &band, "symmetric bound: p10 and p90 inside +-band");
    a->Visit("min_length_m", &min_length_m,
             "on/off-track only: check the segment lengths >= this [m] (default: every length)");
    a->Visit("equals", &equals,
             "mission_outcome only: the expected outcome (`mission_outcome: NAME` is short for "
             "this)");
  }
};

struct Scenario {
  std::string name;
  int64_t seed = 1;
  int trials = 1;
  double duration_s = 120.0;
  sim::PhysicsParams physics;
  sim::VehicleParams vehicle;
  sim::EndEffectorParams end_effector;
  sim::WallParams wall;
  RandomizeParams randomize;
  control::MissionParams mission;
  control::FlightControlParams flight_control;
  sensors::SensorParams sensors;
  estimator::EstimatorParams estimator;
  std::vector<faults::FaultSpec> faults;
  std::map<std::string, ExpectBand> expect;
  std::map<std::string, ExpectBand> expect_batch;
  std::string paper_set;

  template <typename A>
  void Serialize(A* a) {
    a->Visit("name", &name, "scenario name (required)");
    a->Visit("seed", &seed, "random seed of the run");
    a->Visit("trials", &trials, "seeded runs a batch makes of this file (seed, seed+1, ...)");
    a->Visit("duration_s", &duration_s, "hard stop of the simulation [s]");
    a->Visit("physics", &physics, "physics settings");
    a->Visit("vehicle", &vehicle, "quadrotor parameters");
    a->Visit("end_effector", &end_effector, "compliant end-effector parameters");
    a->Visit("wall", &wall, "the wall");
    a->Visit("randomize", &randomize, "per-trial variation drawn from the seed");
    a->Visit("mission", &mission, "wall-following mission");
    a->Visit("flight_control", &flight_control, "PX4-like flight controller");
    a->Visit("sensors", &sensors, "sensor models");
    a->Visit("estimator", &estimator, "tactile odometry");
    a->Visit("faults", &faults, "fault list (empty = nominal)");
    a->Visit("expect", &expect, "regression bands checked by `tacsim check`");
    a->Visit("expect_batch", &expect_batch,
             "regression bands on the statistics pooled over this scenario's trials in a batch "
             "(summary.json), checked by `tacsim check BATCH_DIR`");
    a->Visit("paper_set", &paper_set, "Table II set this scenario reproduces (set1..set5)");
  }
};

}  // namespace tacsim
