#pragma once
// One run: the physics plant, the sensor models, the faults and the onboard flight stack
// (onboard/flight_stack.h: tactile odometry, mission planner, flight controller) on one integer
// tick clock, with the run's log.
//
// Order inside a tick (fixed; docs/architecture.md, "One tick"):
//   0. faults: schedule and draws of the tick; physics overrides (slip friction/damping,
//      contact-loss push-off) written to the model before mj_step1 (sim/fault_physics.h)
//   1. mj_step1: kinematics of the current state; ground truth of the tick
//   2. sensor models sample the truth (each at its own rate; mocap asynchronous)
//   3. onboard: state filter (mocap, gyro), estimator inputs (joints, EE attitude); with
//      mission.feedback: tactile, from t_c on the tactile-inertial filter (IMU, joints)
//   4. planner (20 Hz): mission step; first stable contact starts the odometry
//   5. estimator on a new trackball sample (and its fix of the tactile-inertial filter); one
//      log row
//   6. position loop, attitude/rate loop -> rotor thrust commands
//   7. motor lag, mj_step2: integration
// Accelerometers are read from the previous tick's mj_step2 (one physics step stale).

#include <memory>
#include <string>
#include <vector>

#include "faults/fault_injector.h"
#include "metrics/contact_phase.h"
#include "metrics/mission_outcomes.h"
#include "metrics/run_log.h"
#include "onboard/flight_record.h"
#include "onboard/flight_stack.h"
#include "scenario/scenario.h"
#include "sensors/sensor_suite.h"
#include "sim/estimator_defects.h"
#include "sim/fault_physics.h"
#include "sim/vehicle_plant.h"

namespace tacsim::sim {

/// A mission, fault or run event for events.csv: the row events.csv is read back into.
using RunEvent = metrics::EventRecord;

/// Per-trial values drawn from the seed (scenario `randomize:`).
struct Randomization {
  double wall_yaw_deg = 0.0;
  double initial_yaw_deg = 0.0;
  double friction = 0.0;
  double hinge_rest_deg = 0.0;  ///< angle the unsprung revolute joint rests at before take-off
};

struct RunResult {
  bool ok = true;
  std::string failure;  ///< reason when !ok
  double failure_time_s = 0.0;
  double sim_time_s = 0.0;
  /// the path was flown and the vehicle landed (outcome "completed"); false after an abort, even
  /// one that landed (its outcome names it)
  bool mission_complete = false;
  /// Why the mission ended: control::ToString(MissionOutcome) of the mission, "duration_elapsed"
  /// when duration_s stopped the run before the mission was done, "sim_failed" when !ok.
  std::string mission_outcome = NameOf(metrics::kRunEnds, metrics::RunEnd::kDurationElapsed);
  int64_t t_contact_us = -1;
  int64_t t_aligned_us = -1;
  Randomization randomization;
  Eigen::Matrix3d R_WS_true = Eigen::Matrix3d::Identity();  ///< the wall's true frame
  std::vector<RunEvent> events;
  std::vector<metrics::LogRow> log;
};

/// The flight controller's airframe configuration for a plant (mass and inertia with the EE).
control::AirframeModel MakeAirframe(const VehiclePlant& plant, const VehicleParams& vehicle);

/// The onboard stack's configuration of a scenario flown on `plant`.
onboard::FlightStackConfig MakeFlightStackConfig(const Scenario& scenario,
                                                 const VehiclePlant& plant);

/// The scenario with its per-trial randomisation applied (wall yaw, take-off heading, friction).
Scenario ApplyRandomization(const Scenario& scenario, Randomization* drawn);

class Simulation {
 public:
  /// Builds the model and all components; throws std::runtime_error / std::invalid_argument on a
  /// bad model or parameters. A test defect (core/test_defect.h) of the estimator's
  /// configuration or inputs is applied here (sim/estimator_defects.h).
  explicit Simulation(const Scenario& scenario);
  ~Simulation();

  /// Runs until the mission is done, the duration is reached, or the run diverges.
  RunResult Run();

  /// One tick; false when the run has ended (done, diverged or out of time).
  bool Step();

  /// Records the flight stack's inputs and answers as a flight record (onboard/flight_record.h);
  /// call before the first Step. Off by default: the record allocates as it grows.
  void set_flight_record(bool enabled) { flight_record_enabled_ = enabled; }
  /// The flight record so far (empty unless set_flight_record(true)).
  const std::string& flight_record() const { return flight_record_; }

  /// Log rows on (default) or off; off only to measure what logging costs (`tacsim bench`).
  void set_logging(bool enabled) { logging_ = enabled; }

  const VehiclePlant& plant() const { return plant_; }
  VehiclePlant& plant() { return plant_; }
  const Scenario& scenario() const { return scenario_; }
  const control::MissionOutput& mission_output() const { return stack_.mission_output(); }
  const estimator::EstimatorOutput& estimate() const { return stack_.estimate(); }
  const onboard::FlightStack& flight_stack() const { return stack_; }
  const sensors::SensorSuite& sensors() const { return sensors_; }
  const faults::FaultInjector& fault_injector() const { return faults_; }
  /// The state the flight controller is fed: the mocap filter's, or with mission.feedback:
  /// tactile from t_c on the tactile-inertial filter's.
  control::VehicleState feedback_state() const { return stack_.feedback_state(); }
  Tick tick() const { return tick_; }
  /// The result so far; its events are complete only after Finish() (the tick loop records them
  /// as plain data and turns them into text outside the loop) or a failure.
  const RunResult& result() const { return result_; }
  /// Ends the run early (viewer / renderer).
  RunResult Finish();

 private:
  // an event as the tick loop records it: plain data, no strings, so recording never allocates
  struct PendingEvent {
    int64_t t_us = 0;
    bool is_fault = false;
    control::MissionEvent mission;  ///< when !is_fault
    faults::FaultTransition fault;  ///< when is_fault
  };

  void Fail(const std::string& reason);
  /// metrics.json's mission_outcome for the run as it stands (RunResult::mission_outcome).
  std::string MissionOutcomeName() const;
  /// The approach's body yaw: mission.approach_heading (nominal or the take-off heading).
  double ApproachHeading_rad() const;
  void RecordMissionEvents();
  void RecordFaultEvents(int64_t t_us);
  /// Turns the pending events into result_.events (allocates: outside the tick loop only).
  void FlushEvents();
  void AppendLogRow(const estimator::EstimatorOutput& estimate);
  bool CheckEnvelope();
  /// Fails the run for a feedback loss the stack reported.
  void FailFeedbackLoss(onboard::FeedbackLoss loss);
  /// Mission events, fault anchors and contact times of a planner tick.
  void OnPlannerStepped();
  /// Appends this tick to the flight record when something arrived or changed.
  void RecordFlightTick(const SensorReadings& latest, bool mocap_link_up);

  // randomization_ is filled while scenario_ is initialised: it must be declared first
  Randomization randomization_;
  Scenario scenario_;
  VehiclePlant plant_;
  sensors::SensorSuite sensors_;
  onboard::FlightStack stack_;
  faults::FaultInjector faults_;
  FaultPhysics fault_physics_;
  Eigen::Vector3d n_W_away_ = Eigen::Vector3d::UnitY();  ///< true wall normal, away from the wall
  double physics_dt_s_ = 0.001;
  /// truth: each ball's contact-point slip distance since the last log row [m]
  double slip_since_row_m_[2] = {0.0, 0.0};
  Tick end_tick_ = 0;
  Tick tick_ = 0;
  bool finished_ = false;
  bool logging_ = true;
  metrics::RunLog log_;
  bool flight_record_enabled_ = false;
  std::string flight_record_;
  onboard::FlightRecordTick last_recorded_;   ///< the last tick written to flight_record_
  std::vector<PendingEvent> pending_events_;  ///< reserved at construction
  RunResult result_;
};

}  // namespace tacsim::sim
