#pragma once
// The onboard flight stack: everything that runs on the vehicle, composed once. The simulator,
// `tacsim replay` (its estimation path) and a companion-computer node share it.
//
// In: each tick's newest sensor samples with the flags of the new ones (trackballs, joints, EE
// and body IMU with their attitude filters, motion capture as the link delivers it) and, once,
// the mission's setup. Out: the four rotor thrusts, the estimates, the mission's state and events.
//
// One Step is the onboard part of a tick, in this order:
//   3. state filter (mocap, gyro), estimator inputs (joints, EE attitude); with mission.feedback:
//      tactile, from t_c on the tactile-inertial filter (IMU, joints)
//   4. planner (its own rate): mission step; the first stable contact starts the odometry
//   5. estimator on a new trackball sample (and its fix of the tactile-inertial filter)
//   6. position loop, attitude/rate loop -> rotor thrust commands
// Position feedback that is lost (no motion capture for flight_control.mocap_timeout_s, or at the
// wall no tactile fix for estimator.inertial.hold_s) ends the step at once: the vehicle cannot
// fly on, and the host decides what happens (the simulator fails the run).

#include <array>
#include <cstdint>

#include "control/flight_control_params.h"
#include "control/flight_controller.h"
#include "control/mission.h"
#include "control/mission_params.h"
#include "control/state_filter.h"
#include "core/samples.h"
#include "core/time.h"
#include "core/vehicle_outline.h"
#include "estimator/estimator_params.h"
#include "estimator/tactile_inertial_filter.h"
#include "onboard/estimation_path.h"

namespace tacsim::onboard {

/// Everything the stack is configured with; the defaults are the paper's configuration.
struct FlightStackConfig {
  estimator::EstimatorParams estimator;
  control::MissionParams mission;
  control::FlightControlParams flight_control;
  control::AirframeModel airframe;  ///< the airframe the controller was tuned for
  VehicleOutline outline;           ///< the body's collision shapes: the approach turn's limit
  int64_t loop_rate_hz = 1000;      ///< how often Step is called; every rate must divide it
};

/// Why a step lost its position feedback.
enum class FeedbackLoss {
  kNone,
  kMocapTimeout,    ///< no motion capture for longer than flight_control.mocap_timeout_s
  kTactileTimeout,  ///< at the wall, no tactile fix for longer than estimator.inertial.hold_s
};

/// What one Step produced.
struct FlightStackOutput {
  /// the rotor thrusts [N] to apply until the next attitude-loop tick
  std::array<double, 4> rotor_thrust_n{0.0, 0.0, 0.0, 0.0};
  bool planner_stepped = false;  ///< the mission ran this tick (mission.events are this tick's)
  bool contact_started = false;  ///< the first stable contact (t_c) is this tick
  bool estimate_new = false;     ///< a trackball sample was estimated this tick (`estimate`)
  estimator::EstimatorOutput estimate;
  FeedbackLoss feedback_loss = FeedbackLoss::kNone;
};

class FlightStack {
 public:
  /// @throws std::invalid_argument for an invalid configuration (a rate that does not divide
  /// loop_rate_hz, or the components' own checks).
  explicit FlightStack(const FlightStackConfig& config);

  /// The mission to fly, from the first planner tick on (call before the first Step).
  void Arm(const control::MissionSetup& setup) { setup_ = setup; }
  const control::MissionSetup& armed_setup() const { return setup_; }

  /// One tick of the onboard loop at tick * 1e6 / loop_rate_hz us. `mocap_link_up` is false while
  /// the motion-capture link delivers nothing (the pose in `latest` is then not received).
  /// Allocation-free.
  const FlightStackOutput& Step(Tick tick, const SensorReadings& latest, const SensorFlags& fresh,
                                bool mocap_link_up);

  /// The mission has been reset from its setup (the first planner tick has run).
  bool mission_started() const { return mission_started_; }
  const control::Mission& mission() const { return mission_; }
  const control::MissionOutput& mission_output() const { return mission_output_; }
  const estimator::EstimatorOutput& estimate() const { return estimation_.estimate(); }
  /// The state the flight controller is fed: the mocap filter's, or with mission.feedback:
  /// tactile from t_c on the tactile-inertial filter's.
  control::VehicleState feedback_state() const;
  /// The controller flies on the tactile-inertial estimate (mission.feedback: tactile, from t_c).
  bool tactile_feedback_active() const { return tactile_filter_.started(); }
  const FlightStackOutput& output() const { return output_; }
  const FlightStackConfig& config() const { return config_; }

 private:
  void OnInertialAndMocap(const SensorReadings& latest, const SensorFlags& fresh,
                          bool mocap_link_up);
  bool MocapFresh(int64_t t_us) const;
  bool TactileFresh(int64_t t_us) const;
  void StepPlanner(int64_t t_us, const SensorReadings& latest);
  void StepEstimator(const SensorReadings& latest);
  void StepFlightControl(Tick tick);
  void StartTactileFeedback(const SensorReadings& latest);
  /// The onboard body pose the mission sees: the last mocap received, or the tactile estimate.
  MocapSample OnboardBodyPose() const;

  FlightStackConfig config_;
  TickClock clock_;
  EstimationPath estimation_;
  control::Mission mission_;
  control::MocapStateFilter state_filter_;
  estimator::TactileInertialFilter tactile_filter_;
  control::FlightController flight_controller_;
  Rate planner_rate_, position_rate_, attitude_rate_;
  double position_dt_s_ = 0.01, attitude_dt_s_ = 0.002;
  bool tactile_feedback_ = false;  ///< mission.feedback: tactile
  bool tcp_pressed_ = false;  ///< the last joint sample's compression is above inertial.pressed_d_m
  bool mission_started_ = false;
  control::MissionSetup setup_;
  MocapSample onboard_mocap_body_;  ///< the body pose as last received onboard
  control::MissionOutput mission_output_;
  control::PositionSetpoint setpoint_;
  FlightStackOutput output_;
};

}  // namespace tacsim::onboard
