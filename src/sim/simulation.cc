#include "sim/simulation.h"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <stdexcept>

#include "core/rng.h"
#include "core/rotation.h"

namespace tacsim::sim {
namespace {

ModelSpec MakeModelSpec(const Scenario& scenario) {
  ModelSpec spec;
  spec.physics = scenario.physics;
  spec.vehicle = scenario.vehicle;
  spec.end_effector = scenario.end_effector;
  spec.wall = scenario.wall;
  spec.geometry = scenario.estimator.geometry;
  spec.sensing_ball_diameter_m = scenario.sensors.trackball.ball_diameter_m;
  spec.second_ball_diameter_m = scenario.sensors.trackball.second_ball_diameter_m;
  if (!scenario.physics.model_dir.empty()) spec.model_dir = scenario.physics.model_dir;
  return spec;
}

Rate MakeRate(double rate_hz, int physics_rate_hz, const char* key) {
  const int64_t period = PeriodTicks(rate_hz, physics_rate_hz);
  if (period <= 0) {
    throw std::invalid_argument(std::string(key) + ": rate " + std::to_string(rate_hz) +
                                " Hz does not divide the physics rate");
  }
  return Rate{period, 0};
}

}  // namespace

control::AirframeModel MakeAirframe(const VehiclePlant& plant, const VehicleParams& vehicle) {
  // the controller's configuration: the nominal airframe it was built for (mass and inertia of
  // the vehicle with its end-effector), not a live readout of the simulator
  control::AirframeModel airframe;
  airframe.mass_kg = plant.world().VehicleMass();
  double inertia[9];
  plant.world().VehicleInertia(inertia);
  airframe.inertia_B_kgm2 = Eigen::Map<Eigen::Matrix<double, 3, 3, Eigen::RowMajor>>(inertia);
  airframe.rotors = XRotorLayout(vehicle.rotor_arm_m);
  airframe.torque_coeff_m = vehicle.rotor_torque_coeff_m;
  airframe.max_thrust_n = vehicle.rotor_max_thrust_n;
  return airframe;
}

Scenario ApplyRandomization(const Scenario& scenario, Randomization* drawn) {
  Scenario effective = scenario;
  RandomStream stream(static_cast<uint64_t>(scenario.seed), StreamId::kInitialPerturbation);
  // always draw all three, so enabling one jitter never changes another's value
  const double u_wall = stream.Uniform(-1.0, 1.0);
  const double u_yaw = stream.Uniform(-1.0, 1.0);
  const double u_friction = stream.Uniform(-1.0, 1.0);
  const double u_hinge = stream.Uniform(-1.0, 1.0);  // drawn last: earlier draws keep their values
  drawn->wall_yaw_deg = u_wall * scenario.randomize.wall_yaw_deg;
  drawn->initial_yaw_deg = u_yaw * scenario.randomize.initial_yaw_deg;
  drawn->friction = u_friction * scenario.randomize.friction;
  drawn->hinge_rest_deg = u_hinge * scenario.randomize.hinge_rest_deg;
  effective.wall.yaw_deg += drawn->wall_yaw_deg;
  effective.vehicle.start_yaw_deg += drawn->initial_yaw_deg;
  effective.wall.friction = std::max(0.0, effective.wall.friction + drawn->friction);
  return effective;
}

static VehiclePlant MakePlant(const Scenario& scenario) {
  try {
    return VehiclePlant(MakeModelSpec(scenario));
  } catch (const std::exception& e) {
    throw std::runtime_error(std::string("physics.model_dir: ") + e.what());
  }
}

Simulation::Simulation(const Scenario& scenario)
    : scenario_(ApplyRandomization(scenario, &randomization_)),
      plant_(MakePlant(scenario_)),
      sensors_(scenario_.sensors, scenario_.physics.rate_hz, static_cast<uint64_t>(scenario_.seed)),
      odometry_(DefectiveEstimatorParams(scenario_.estimator)),
      mission_(scenario_.mission, scenario_.estimator.geometry),
      state_filter_(scenario_.flight_control.velocity_filter_hz),
      tactile_filter_(scenario_.estimator.inertial, scenario_.estimator.geometry),
      tactile_feedback_(scenario_.mission.feedback == "tactile"),
      flight_controller_(scenario_.flight_control, MakeAirframe(plant_, scenario_.vehicle)),
      faults_(scenario_.faults, scenario_.physics.rate_hz, static_cast<uint64_t>(scenario_.seed)),
      fault_physics_(&plant_.world()) {
  // only the IMUs read MuJoCo's sensors
  plant_.SetSensorReads({sensors_.ee_imu_sensor().rate(), sensors_.body_imu_sensor().rate()});
  const int rate = scenario_.physics.rate_hz;
  planner_rate_ = MakeRate(scenario_.mission.planner_rate_hz, rate, "mission.planner_rate_hz");
  position_rate_ =
      MakeRate(scenario_.flight_control.position_rate_hz, rate, "flight_control.position_rate_hz");
  attitude_rate_ =
      MakeRate(scenario_.flight_control.attitude_rate_hz, rate, "flight_control.attitude_rate_hz");
  position_dt_s_ = static_cast<double>(position_rate_.period_ticks) / rate;
  attitude_dt_s_ = static_cast<double>(attitude_rate_.period_ticks) / rate;
  physics_dt_s_ = 1.0 / rate;
  end_tick_ = static_cast<Tick>(std::llround(scenario_.duration_s * rate));

  const double trackball_rate = scenario_.sensors.trackball.rate_hz;
  log_.Reserve(static_cast<size_t>(scenario_.duration_s * trackball_rate) + 2);
  result_.events.reserve(256);
  pending_events_.reserve(1024);
  result_.randomization = randomization_;
  // the unsprung revolute joint rests wherever it was left; the encoder is zeroed at take-off,
  // so this angle becomes a constant theta offset of the whole flight
  const double hinge_limit_deg = scenario_.end_effector.hinge_range_deg;
  plant_.SetHingeAngle(
      std::clamp(randomization_.hinge_rest_deg, -hinge_limit_deg, hinge_limit_deg) * kDegToRad);
  result_.R_WS_true = Rz(kPi + scenario_.wall.yaw_deg * kDegToRad);
  n_W_away_ = result_.R_WS_true * Eigen::Vector3d::UnitY();
}

Simulation::~Simulation() = default;

void Simulation::Fail(const std::string& reason) {
  if (!result_.ok) return;
  result_.ok = false;
  result_.failure = reason;
  result_.failure_time_s = plant_.clock().ToSeconds(tick_);
  FlushEvents();  // the events of the run so far come before the failure
  result_.events.push_back({plant_.clock().ToMicros(tick_), "run_failed", reason});
  finished_ = true;
}

bool Simulation::MocapFresh(int64_t t_us) {
  // on the ground before take-off and after landing the position loop is not flying; on the
  // tactile feedback it does not need motion capture
  if (!started_ || mission_.done() || tactile_filter_.started()) return true;
  const int64_t age_us = state_filter_.MocapAgeMicros(t_us);
  const double timeout_s = scenario_.flight_control.mocap_timeout_s;
  if (age_us < 0 || 1e-6 * static_cast<double>(age_us) <= timeout_s) return true;
  char reason[128];
  std::snprintf(reason, sizeof(reason),
                "position feedback lost: no motion capture for %.3g s "
                "(flight_control.mocap_timeout_s)",
                timeout_s);
  Fail(reason);
  return false;
}

bool Simulation::TactileFresh(int64_t t_us) {
  if (!tactile_filter_.started()) return true;
  const control::MissionState state = mission_.state();
  // at the wall the fixes must keep coming; departing and landing fly on the IMU alone
  const bool at_wall =
      state == control::MissionState::kContact || state == control::MissionState::kAlign ||
      state == control::MissionState::kFollow || state == control::MissionState::kLostContact;
  const int64_t age_us = tactile_filter_.FixAgeMicros(t_us);
  const double hold_s = scenario_.estimator.inertial.hold_s;
  if (!at_wall || age_us < 0 || 1e-6 * static_cast<double>(age_us) <= hold_s) return true;
  char reason[128];
  std::snprintf(reason, sizeof(reason),
                "position feedback lost: no tactile fix for %.3g s (estimator.inertial.hold_s)",
                hold_s);
  Fail(reason);
  return false;
}

void Simulation::StartTactileFeedback(const sensors::SensorReadings& s) {
  estimator::WallFrameInW wall;
  wall.yaw_WS_rad = mission_output_.yaw_WS_rad;
  wall.p_WO_c = mission_output_.p_WO_c;
  const control::VehicleState& mocap = state_filter_.state();
  estimator::InitialBodyState body;
  body.t_us = s.body_attitude.t_us;  // the filter predicts from the IMU's clock on
  body.p_WB = mocap.p_WB;
  body.v_WB_W = mocap.v_WB_W;
  body.q_WB = mocap.q_WB;
  tactile_filter_.Start(wall, body, s.body_attitude);
}

MocapSample Simulation::OnboardBodyPose() const {
  if (!tactile_filter_.started()) return onboard_mocap_body_;
  const estimator::InertialEstimate& e = tactile_filter_.estimate();
  MocapSample pose;
  pose.t_us = e.t_us;
  pose.p_W = e.p_WB;
  pose.q_W = e.q_WB;
  return pose;
}

control::VehicleState Simulation::feedback_state() const {
  if (!tactile_filter_.started()) return state_filter_.state();
  const estimator::InertialEstimate& e = tactile_filter_.estimate();
  control::VehicleState state;
  state.t_us = e.t_us;
  state.p_WB = e.p_WB;
  state.v_WB_W = e.v_WB_W;
  state.q_WB = e.q_WB;
  state.w_WB_B = e.w_WB_B;
  state.valid = e.valid;
  return state;
}

bool Simulation::CheckEnvelope() {
  const Truth& truth = plant_.truth();
  const Eigen::Vector3d& p = truth.p_WB;
  if (std::abs(p.x()) > 30.0 || std::abs(p.y()) > 30.0 || p.z() > 15.0 || p.z() < -0.5) {
    Fail("left the bounding box");
    return false;
  }
  const double tilt_cos = (truth.q_WB * Eigen::Vector3d::UnitZ()).z();
  if (tilt_cos < std::cos(75.0 * kDegToRad)) {
    Fail("attitude lost (tilt above 75 deg)");
    return false;
  }
  if (truth.vehicle_touches_wall) {
    Fail("crashed into the wall (a rotor disk or the frame touched it)");
    return false;
  }
  // an airborne vehicle that comes down on the floor fast has crashed
  if (started_ && mission_.state() != control::MissionState::kTakeoff &&
      mission_.state() != control::MissionState::kLand &&
      mission_.state() != control::MissionState::kDone &&
      p.z() < scenario_.vehicle.leg_height_m + 0.02 && truth.v_WB_W.z() < -0.5) {
    Fail("crashed into the floor");
    return false;
  }
  return true;
}

void Simulation::RecordMissionEvents() {
  for (const control::MissionEvent& event : mission_output_.events) {
    PendingEvent pending;
    pending.t_us = event.t_us;
    pending.mission = event;
    pending_events_.push_back(pending);
  }
}

void Simulation::RecordFaultEvents(int64_t t_us) {
  for (int k = 0; k < faults_.transition_count(); ++k) {
    PendingEvent pending;
    pending.t_us = t_us;
    pending.is_fault = true;
    pending.fault = faults_.transition(k);
    pending_events_.push_back(pending);
  }
}

void Simulation::FlushEvents() {
  for (const PendingEvent& pending : pending_events_) {
    if (pending.is_fault) {
      result_.events.push_back({pending.t_us, pending.fault.started ? "fault_start" : "fault_stop",
                                faults_.Describe(pending.fault)});
      continue;
    }
    const control::MissionEvent& event = pending.mission;
    std::string detail;
    if (event.type == control::MissionEventType::kStateChanged) {
      detail = std::string(control::ToString(event.from)) + "->" + control::ToString(event.to);
    }
    result_.events.push_back({pending.t_us, control::ToString(event.type), detail});
  }
  pending_events_.clear();  // keeps the capacity
}

void Simulation::AppendLogRow(const estimator::EstimatorOutput& estimate) {
  const Truth& truth = plant_.truth();
  const sensors::SensorReadings& s = sensors_.latest();
  metrics::LogRow row;
  row.t_us = truth.t_us;
  row.mission_state = static_cast<int>(mission_output_.state);
  row.p_WB = truth.p_WB;
  row.q_WB = truth.q_WB;
  row.p_WO = truth.p_WO;
  row.d_m = truth.d_m;
  row.theta_rad = truth.theta_rad;
  row.p_W_wall = truth.p_W_wall;
  row.yaw_W_wall_rad = YawOf(truth.q_W_wall.toRotationMatrix());
  for (int i = 0; i < 2; ++i) {
    row.normal_force_n[i] = truth.ball[i].normal_force_n;
    row.ball_contact[i] = truth.ball[i].in_contact;
  }
  row.slip_speed_mps = truth.ball[0].v_slip_W.norm();
  for (int i = 0; i < 2; ++i) {
    row.true_slip_m[i] = slip_since_row_m_[i];
    slip_since_row_m_[i] = 0.0;
  }
  row.est_slip = static_cast<int>(estimate.slip);
  row.tb_t_us = s.trackball[0].t_us;
  row.tb_counts_x = s.trackball[0].counts_x;
  row.tb_counts_z = s.trackball[0].counts_z;
  row.tb2_counts_x = s.trackball[1].counts_x;
  row.tb2_counts_z = s.trackball[1].counts_z;
  row.joint_t_us = s.joints.t_us;
  row.joint_d_m = s.joints.d_m;
  row.joint_d_vel_mps = s.joints.d_vel_mps;
  row.joint_theta_rad = s.joints.theta_rad;
  row.joint_theta_vel_radps = s.joints.theta_vel_radps;
  row.imu_t_us = s.ee_attitude.t_us;
  row.phi_imu_rad = s.ee_attitude.phi_rad;
  row.theta_imu_rad = s.ee_attitude.theta_rad;
  row.mocap_p_WB = s.mocap_body.p_W;
  row.mocap_q_WB = s.mocap_body.q_W;
  row.mocap_p_W_wall = s.mocap_wall.p_W;
  row.mocap_q_W_wall = s.mocap_wall.q_W;
  row.est_valid = estimate.valid;
  row.p_SO_est = estimate.p_SO;
  row.p_SB_est = estimate.p_SB;
  row.gamma_SB_est_rad = estimate.yaw_SB_rad;
  row.p_WB_des = mission_output_.p_WB_des;
  row.yaw_des_rad = mission_output_.yaw_des_rad;
  row.pid_offset_m = mission_output_.pid_offset_m;
  row.in_contact = mission_output_.in_contact;
  row.aligned = mission_output_.aligned;
  row.trajectory_active = mission_output_.trajectory_active;
  row.fault_flags = faults_.active_flags();
  if (mission_output_.wall_frame_valid) {
    row.p_SB_feedback =
        mission_output_.R_WS.transpose() * (feedback_state().p_WB - mission_output_.p_WO_c);
  }
  row.feedback_tactile = tactile_filter_.started();
  row.p_SO_des = mission_output_.p_SO_des;
  if (!log_.Append(row) && result_.ok) Fail("log capacity exhausted");
}

bool Simulation::Step() {
  if (finished_) return false;
  if (tick_ >= end_tick_) {
    finished_ = true;
    return false;
  }
  const int64_t t_us = plant_.clock().ToMicros(tick_);
  // faults of this tick; the physics ones must be in the model before mj_step1 builds contacts
  faults_.Update(tick_, {sensors_.trackball_sensor(0).rate().Due(tick_),
                         sensors_.joint_sensor().rate().Due(tick_)});
  RecordFaultEvents(t_us);
  fault_physics_.Apply(faults_.physics_faults(), n_W_away_);
  if (!plant_.BeginTick(tick_)) {
    Fail(plant_.divergence().reason);
    return false;
  }
  const Truth& truth = plant_.truth();
  if (!CheckEnvelope()) return false;
  // slip truth of this tick, summed until the next log row (the trackball sample's window)
  for (int i = 0; i < 2; ++i) slip_since_row_m_[i] += truth.ball[i].v_slip_W.norm() * physics_dt_s_;

  if (!started_) {
    // power-up: encoders zeroed at take-off, trackball driver reset (system-spec 2.1, 2.2)
    sensors_.ZeroRotary(truth);
    sensors_.ZeroTrackballs();
  }
  sensors_.Update(truth, tick_, faults_.sensor_faults());
  const sensors::SensorReadings& s = sensors_.latest();
  if (sensors_.body_imu_new()) {
    state_filter_.OnGyro(s.body_imu.t_us, s.body_imu.gyro_radps);
    if (tactile_filter_.started()) tactile_filter_.OnImu(s.body_imu, s.body_attitude);
  }
  // what the vehicle receives of the motion capture (all of it unless a mocap_dropout holds it)
  const bool mocap_link_up = !faults_.sensor_faults().mocap_body.link_down;
  if (mocap_link_up) onboard_mocap_body_ = s.mocap_body;
  if (sensors_.updated().mocap_body && mocap_link_up) state_filter_.OnMocap(s.mocap_body);
  if (!MocapFresh(t_us)) return false;
  if (sensors_.joints_new()) {
    odometry_.OnJoints(DefectiveJoints(s.joints));
    // a tactile fix needs the TCP on the wall: the joint compressed, in a contact state (the
    // mission notices a loss only contact_lost_s later, and a ball off the wall reads no motion,
    // which taken as the truth would hold the estimate still while the body moves)
    tcp_pressed_ = s.joints.d_m < -scenario_.estimator.inertial.pressed_d_m;
    if (tactile_filter_.started() && mission_output_.in_contact && tcp_pressed_) {
      tactile_filter_.OnJointsInContact(s.joints);
    }
  }
  if (sensors_.ee_attitude_new()) odometry_.OnEeAttitude(s.ee_attitude);
  if (sensors_.updated().body_attitude) odometry_.OnBodyAttitude(s.body_attitude);

  if (planner_rate_.Due(tick_)) {
    control::MissionInputs inputs;
    inputs.t_us = t_us;
    inputs.body = OnboardBodyPose();
    inputs.joint = s.joints;
    inputs.trackball = s.trackball[0];
    if (!started_) {
      const control::MissionSetup setup = control::MakeApproachSetup(
          scenario_.mission, scenario_.estimator.geometry, truth.p_WB, ApproachHeading_rad(),
          Eigen::Vector2d(scenario_.wall.position_m[0], scenario_.wall.position_m[1]),
          (scenario_.wall.yaw_deg - randomization_.wall_yaw_deg) * kDegToRad);
      mission_.Reset(setup, inputs);
      started_ = true;
    }
    mission_output_ = mission_.Step(inputs);
    RecordMissionEvents();
    if (mission_.ContactStartedThisTick()) {
      odometry_.StartContact(t_us);
      if (tactile_feedback_) StartTactileFeedback(s);
      result_.t_contact_us = t_us;
      faults_.MarkAnchor(faults::FaultAnchor::kContact, tick_);
    }
    if (mission_output_.events.Contains(control::MissionEventType::kTrajectoryStarted)) {
      faults_.MarkAnchor(faults::FaultAnchor::kPathStart, tick_);
    }
    if (mission_output_.events.Contains(control::MissionEventType::kContactLost)) {
      odometry_.StopContact(t_us);
      tactile_filter_.RebaseWallFixes();
    }
    if (mission_output_.events.Contains(control::MissionEventType::kContactRegained)) {
      odometry_.StartContact(t_us);
    }
    if (result_.t_aligned_us < 0 && mission_output_.t_aligned_us >= 0) {
      result_.t_aligned_us = mission_output_.t_aligned_us;
    }
    setpoint_.p_WB = mission_output_.p_WB_des;
    setpoint_.v_WB_W_ff = mission_output_.v_WB_ff_mps;
    setpoint_.yaw_rad = mission_output_.yaw_des_rad;
  }

  if (sensors_.trackball_new(0)) {
    estimator::EstimatorOutput estimate;
    odometry_.OnTrackballs(s.trackball[0], s.trackball[1], &estimate);
    if (tactile_filter_.started() && estimate.valid && mission_output_.in_contact && tcp_pressed_) {
      // stamped with the trackball sample: the median delays a change of speed by a sample, but
      // at a steady speed its sum is not behind (measured: a 50 ms lag put the fix 5 mm ahead)
      tactile_filter_.OnWallFix(estimate.t_us, estimate.p_SB);
    }
    if (logging_) AppendLogRow(estimate);
  }
  if (!TactileFresh(t_us)) return false;

  const bool motors_off = mission_.done();
  const control::VehicleState feedback = feedback_state();
  if (position_rate_.Due(tick_) && feedback.valid && !motors_off) {
    flight_controller_.UpdatePosition(feedback, setpoint_, position_dt_s_);
  }
  if (attitude_rate_.Due(tick_)) {
    const control::RotorCommand command =
        motors_off ? flight_controller_.Idle()
                   : flight_controller_.UpdateAttitude(feedback, attitude_dt_s_);
    for (int i = 0; i < 4; ++i) rotor_command_n_[i] = command.thrust_n[i];
  }
  if (!plant_.EndTick(rotor_command_n_)) {
    Fail(plant_.divergence().reason);
    return false;
  }
  ++tick_;
  if (mission_.done()) {
    // DONE is also reached by landing after an abort: only a finished path is a complete mission
    result_.mission_complete = mission_.outcome() == control::MissionOutcome::kCompleted;
    finished_ = true;
    return false;
  }
  return true;
}

RunResult Simulation::Finish() {
  finished_ = true;
  // windows still open at the end of the run stop here, so every start has its stop
  faults_.StopAll();
  RecordFaultEvents(plant_.clock().ToMicros(tick_));
  FlushEvents();
  result_.sim_time_s = plant_.clock().ToSeconds(tick_);
  result_.mission_outcome = MissionOutcomeName();
  result_.log = log_.rows();
  return result_;
}

double Simulation::ApproachHeading_rad() const {
  // "nominal": the commanded heading; the take-off jitter is where the vehicle happened to stand
  const double jitter_deg =
      scenario_.mission.approach_heading == "takeoff" ? 0.0 : randomization_.initial_yaw_deg;
  return (scenario_.vehicle.start_yaw_deg - jitter_deg) * kDegToRad;
}

std::string Simulation::MissionOutcomeName() const {
  if (!result_.ok) return "sim_failed";
  const control::MissionOutcome outcome = mission_.outcome();
  // an abort is the reason even when the run ends before the vehicle has landed
  if (outcome == control::MissionOutcome::kInProgress) return "duration_elapsed";
  return control::ToString(outcome);
}

RunResult Simulation::Run() {
  while (Step()) {
  }
  return Finish();
}

}  // namespace tacsim::sim
