#include "onboard/flight_stack.h"

#include <stdexcept>
#include <string>

#include "control/mission_params.h"

namespace tacsim::onboard {
namespace {

Rate MakeRate(double rate_hz, int64_t loop_rate_hz, const char* key) {
  const int64_t period = PeriodTicks(rate_hz, loop_rate_hz);
  if (period <= 0) {
    throw std::invalid_argument(std::string(key) + ": rate " + std::to_string(rate_hz) +
                                " Hz does not divide the physics rate");
  }
  return Rate{period, 0};
}

TickClock MakeClock(int64_t loop_rate_hz) {
  if (loop_rate_hz <= 0 || 1000000 % loop_rate_hz != 0) {
    throw std::invalid_argument("loop_rate_hz: " + std::to_string(loop_rate_hz) +
                                " Hz does not divide 1 MHz");
  }
  return TickClock{1000000 / loop_rate_hz};
}

}  // namespace

FlightStack::FlightStack(const FlightStackConfig& config)
    : config_(config),
      clock_(MakeClock(config.loop_rate_hz)),
      estimation_(config.estimator),
      mission_(config.mission, config.estimator.geometry, config.outline),
      state_filter_(config.flight_control.velocity_filter_hz),
      tactile_filter_(config.estimator.inertial, config.estimator.geometry),
      flight_controller_(config.flight_control, config.airframe),
      tactile_feedback_(ValueOf(control::kFeedbackModes, config.mission.feedback) ==
                        control::FeedbackMode::kTactile) {
  const int64_t rate = config.loop_rate_hz;
  planner_rate_ = MakeRate(config.mission.planner_rate_hz, rate, "mission.planner_rate_hz");
  position_rate_ =
      MakeRate(config.flight_control.position_rate_hz, rate, "flight_control.position_rate_hz");
  attitude_rate_ =
      MakeRate(config.flight_control.attitude_rate_hz, rate, "flight_control.attitude_rate_hz");
  position_dt_s_ = static_cast<double>(position_rate_.period_ticks) / static_cast<double>(rate);
  attitude_dt_s_ = static_cast<double>(attitude_rate_.period_ticks) / static_cast<double>(rate);
}

const FlightStackOutput& FlightStack::Step(Tick tick, const SensorReadings& latest,
                                           const SensorFlags& fresh, bool mocap_link_up) {
  const int64_t t_us = clock_.ToMicros(tick);
  output_.planner_stepped = false;
  output_.contact_started = false;
  output_.estimate_new = false;
  output_.feedback_loss = FeedbackLoss::kNone;

  OnInertialAndMocap(latest, fresh, mocap_link_up);
  if (!MocapFresh(t_us)) {
    output_.feedback_loss = FeedbackLoss::kMocapTimeout;
    return output_;
  }
  if (fresh.joints) {
    // a tactile fix needs the TCP on the wall: the joint compressed, in a contact state (the
    // mission notices a loss only contact_lost_s later, and a ball off the wall reads no motion,
    // which taken as the truth would hold the estimate still while the body moves)
    tcp_pressed_ = latest.joints.d_m < -config_.estimator.inertial.pressed_d_m;
    if (tactile_filter_.started() && mission_output_.in_contact && tcp_pressed_) {
      tactile_filter_.OnJointsInContact(latest.joints);
    }
  }
  estimation_.OnSamples(latest, fresh);

  if (planner_rate_.Due(tick)) StepPlanner(t_us, latest);
  if (fresh.trackball[0]) StepEstimator(latest);
  if (!TactileFresh(t_us)) {
    output_.feedback_loss = FeedbackLoss::kTactileTimeout;
    return output_;
  }
  StepFlightControl(tick);
  return output_;
}

void FlightStack::OnInertialAndMocap(const SensorReadings& latest, const SensorFlags& fresh,
                                     bool mocap_link_up) {
  if (fresh.body_imu) {
    state_filter_.OnGyro(latest.body_imu.t_us, latest.body_imu.gyro_radps);
    if (tactile_filter_.started()) tactile_filter_.OnImu(latest.body_imu, latest.body_attitude);
  }
  if (mocap_link_up) onboard_mocap_body_ = latest.mocap_body;
  if (fresh.mocap_body && mocap_link_up) state_filter_.OnMocap(latest.mocap_body);
}

bool FlightStack::MocapFresh(int64_t t_us) const {
  // on the ground before take-off and after landing the position loop is not flying; on the
  // tactile feedback it does not need motion capture
  if (!mission_started_ || mission_.done() || tactile_filter_.started()) return true;
  const int64_t age_us = state_filter_.MocapAgeMicros(t_us);
  return age_us < 0 || 1e-6 * static_cast<double>(age_us) <= config_.flight_control.mocap_timeout_s;
}

bool FlightStack::TactileFresh(int64_t t_us) const {
  if (!tactile_filter_.started()) return true;
  const control::MissionState state = mission_.state();
  // at the wall the fixes must keep coming; departing and landing fly on the IMU alone
  const bool at_wall =
      state == control::MissionState::kContact || state == control::MissionState::kAlign ||
      state == control::MissionState::kFollow || state == control::MissionState::kLostContact;
  const int64_t age_us = tactile_filter_.FixAgeMicros(t_us);
  return !at_wall || age_us < 0 ||
         1e-6 * static_cast<double>(age_us) <= config_.estimator.inertial.hold_s;
}

void FlightStack::StepPlanner(int64_t t_us, const SensorReadings& latest) {
  control::MissionInputs inputs;
  inputs.t_us = t_us;
  inputs.body = OnboardBodyPose();
  inputs.joint = latest.joints;
  inputs.trackball = latest.trackball[0];
  if (!mission_started_) {
    mission_.Reset(setup_, inputs);
    mission_started_ = true;
  }
  mission_output_ = mission_.Step(inputs);
  output_.planner_stepped = true;
  const control::MissionEventList& events = mission_output_.events;
  if (mission_.ContactStartedThisTick()) {
    estimation_.OnContactStarted(t_us);
    if (tactile_feedback_) StartTactileFeedback(latest);
    output_.contact_started = true;
  }
  if (events.Contains(control::MissionEventType::kContactLost)) {
    estimation_.OnContactStopped(t_us);
    tactile_filter_.RebaseWallFixes();
  }
  if (events.Contains(control::MissionEventType::kContactRegained)) {
    estimation_.OnContactStarted(t_us);
  }
  setpoint_.p_WB = mission_output_.p_WB_des;
  setpoint_.v_WB_W_ff = mission_output_.v_WB_ff_mps;
  setpoint_.yaw_rad = mission_output_.yaw_des_rad;
}

void FlightStack::StepEstimator(const SensorReadings& latest) {
  estimator::EstimatorOutput& estimate = output_.estimate;
  estimate = estimator::EstimatorOutput();
  estimation_.OnTrackballs(latest, &estimate);
  output_.estimate_new = true;
  if (tactile_filter_.started() && estimate.valid && mission_output_.in_contact && tcp_pressed_) {
    // stamped with the trackball sample: the median delays a change of speed by a sample, but
    // at a steady speed its sum is not behind (measured: a 50 ms lag put the fix 5 mm ahead)
    tactile_filter_.OnWallFix(estimate.t_us, estimate.p_SB);
  }
}

void FlightStack::StepFlightControl(Tick tick) {
  const bool motors_off = mission_.done();
  const control::VehicleState feedback = feedback_state();
  if (position_rate_.Due(tick) && feedback.valid && !motors_off) {
    flight_controller_.UpdatePosition(feedback, setpoint_, position_dt_s_);
  }
  if (attitude_rate_.Due(tick)) {
    const control::RotorCommand command =
        motors_off ? flight_controller_.Idle()
                   : flight_controller_.UpdateAttitude(feedback, attitude_dt_s_);
    for (int i = 0; i < 4; ++i) output_.rotor_thrust_n[i] = command.thrust_n[i];
  }
}

void FlightStack::StartTactileFeedback(const SensorReadings& latest) {
  estimator::WallFrameInW wall;
  wall.yaw_WS_rad = mission_output_.yaw_WS_rad;
  wall.p_WO_c = mission_output_.p_WO_c;
  const control::VehicleState& mocap = state_filter_.state();
  estimator::InitialBodyState body;
  body.t_us = latest.body_attitude.t_us;  // the filter predicts from the IMU's clock on
  body.p_WB = mocap.p_WB;
  body.v_WB_W = mocap.v_WB_W;
  body.q_WB = mocap.q_WB;
  tactile_filter_.Start(wall, body, latest.body_attitude);
}

MocapSample FlightStack::OnboardBodyPose() const {
  if (!tactile_filter_.started()) return onboard_mocap_body_;
  const estimator::InertialEstimate& e = tactile_filter_.estimate();
  MocapSample pose;
  pose.t_us = e.t_us;
  pose.p_W = e.p_WB;
  pose.q_W = e.q_WB;
  return pose;
}

control::VehicleState FlightStack::feedback_state() const {
  if (!tactile_filter_.started()) return state_filter_.state();
  return static_cast<const VehicleState&>(tactile_filter_.estimate());
}

}  // namespace tacsim::onboard
