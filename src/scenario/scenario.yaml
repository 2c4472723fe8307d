# The schema of "scenario/scenario.h": each field once (key, type, default, doc).
# tacsim_param_gen (tools/param_gen; the format at the top of param_gen.cc) writes that header
# into the build tree at build time (docs/architecture.md, "Configuration").
namespace: tacsim
doc: "The scenario: one YAML file, every key with a documented default except `name`
  (docs/scenarios.md, \"Scenario file\"). Plain data; src/scenario/scenario_io reads and writes it."
includes:
  - control/flight_control_params.h
  - control/mission_params.h
  - estimator/estimator_params.h
  - faults/fault_spec.h
  - scenario/model_params.h
  - sensors/sensor_params.h
structs:
  - name: RandomizeParams
    fields:
      - key: wall_yaw_deg
        type: double
        default: 0.0
        doc: "+- uniform jitter of wall.yaw_deg [deg]"
      - key: initial_yaw_deg
        type: double
        default: 0.0
        doc: "+- uniform jitter of the take-off heading [deg]"
      - key: friction
        type: double
        default: 0.0
        doc: "+- uniform jitter of wall.friction"
      - key: hinge_rest_deg
        type: double
        default: 0.0
        doc: "+- uniform jitter of the revolute EE joint's rest angle on the ground; the encoder is
          zeroed there at take-off, so it is a constant theta offset (and yaw error) for the whole
          flight [deg]"
  - name: ExpectBand
    doc: "A regression band on one metric: min/max bounds, or a symmetric +-band."
    fields:
      - key: min
        type: std::optional<double>
        doc: "lower bound"
      - key: max
        type: std::optional<double>
        doc: "upper bound"
      - key: band
        type: std::optional<double>
        doc: "symmetric bound: p10 and p90 inside +-band"
      - key: min_length_m
        type: std::optional<double>
        doc: "on/off-track only: check the segment lengths >= this [m] (default: every length)"
      - key: equals
        type: std::string
        doc: "mission_outcome only: the expected outcome (`mission_outcome: NAME` is short for
          this)"
  - name: Scenario
    fields:
      - key: name
        type: std::string
        doc: "scenario name (required)"
      - key: seed
        type: int64_t
        default: 1
        doc: "random seed of the run"
      - key: trials
        type: int
        default: 1
        doc: "seeded runs a batch makes of this file (seed, seed+1, ...)"
      - key: duration_s
        type: double
        default: 120.0
        doc: "hard stop of the simulation [s]"
      - key: physics
        type: sim::PhysicsParams
        doc: "physics settings"
      - key: vehicle
        type: sim::VehicleParams
        doc: "quadrotor parameters"
      - key: end_effector
        type: sim::EndEffectorParams
        doc: "compliant end-effector parameters"
      - key: wall
        type: sim::WallParams
        doc: "the wall"
      - key: randomize
        type: RandomizeParams
        doc: "per-trial variation drawn from the seed"
      - key: mission
        type: control::MissionParams
        doc: "wall-following mission"
      - key: flight_control
        type: control::FlightControlParams
        doc: "PX4-like flight controller"
      - key: sensors
        type: sensors::SensorParams
        doc: "sensor models"
      - key: estimator
        type: estimator::EstimatorParams
        doc: "tactile odometry"
      - key: faults
        type: std::vector<faults::FaultSpec>
        doc: "fault list (empty = nominal)"
      - key: expect
        type: std::map<std::string, ExpectBand>
        doc: "regression bands checked by `tacsim check`"
      - key: expect_batch
        type: std::map<std::string, ExpectBand>
        doc: "regression bands on the statistics pooled over this scenario's trials in a batch
          (summary.json), checked by `tacsim check BATCH_DIR`"
      - key: paper_set
        type: std::string
        doc: "Table II set this scenario reproduces (set1..set5)"
