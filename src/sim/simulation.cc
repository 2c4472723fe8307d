#include "sim/simulation.h"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <stdexcept>

#include "control/mission_params.h"
#include "core/rng.h"
#include "core/rotation.h"
#include "core/vehicle_outline.h"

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

onboard::FlightStackConfig MakeFlightStackConfig(const Scenario& scenario,
                                                 const VehiclePlant& plant) {
  onboard::FlightStackConfig config;
  config.estimator = DefectiveEstimatorParams(scenario.estimator);
  config.mission = scenario.mission;
  config.flight_control = scenario.flight_control;
  config.airframe = MakeAirframe(plant, scenario.vehicle);
  config.outline = MakeVehicleOutline(scenario.vehicle.rotor_arm_m, scenario.vehicle.leg_height_m);
  config.loop_rate_hz = scenario.physics.rate_hz;
  return config;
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
      stack_(MakeFlightStackConfig(scenario_, plant_)),
      faults_(scenario_.faults, scenario_.physics.rate_hz, static_cast<uint64_t>(scenario_.seed)),
      fault_physics_(&plant_.world()) {
  // only the IMUs read MuJoCo's sensors
  plant_.SetSensorReads({sensors_.ee_imu_sensor().rate(), sensors_.body_imu_sensor().rate()});
  const int rate = scenario_.physics.rate_hz;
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
  result_.events.push_back({plant_.clock().ToMicros(tick_),
                            metrics::ToString(metrics::RunEventType::kRunFailed), reason});
  finished_ = true;
}

void Simulation::FailFeedbackLoss(onboard::FeedbackLoss loss) {
  char reason[128];
  if (loss == onboard::FeedbackLoss::kMocapTimeout) {
    std::snprintf(reason, sizeof(reason),
                  "position feedback lost: no motion capture for %.3g s "
                  "(flight_control.mocap_timeout_s)",
                  scenario_.flight_control.mocap_timeout_s);
  } else {
    std::snprintf(reason, sizeof(reason),
                  "position feedback lost: no tactile fix for %.3g s (estimator.inertial.hold_s)",
                  scenario_.estimator.inertial.hold_s);
  }
  Fail(reason);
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
  const control::MissionState state = stack_.mission().state();
  if (stack_.mission_started() && state != control::MissionState::kTakeoff &&
      state != control::MissionState::kLand && state != control::MissionState::kDone &&
      p.z() < scenario_.vehicle.leg_height_m + 0.02 && truth.v_WB_W.z() < -0.5) {
    Fail("crashed into the floor");
    return false;
  }
  return true;
}

void Simulation::RecordMissionEvents() {
  for (const control::MissionEvent& event : stack_.mission_output().events) {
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
      const metrics::RunEventType type = pending.fault.started ? metrics::RunEventType::kFaultStart
                                                               : metrics::RunEventType::kFaultStop;
      result_.events.push_back(
          {pending.t_us, metrics::ToString(type), faults_.Describe(pending.fault)});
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
  const SensorReadings& s = sensors_.latest();
  const control::MissionOutput& mission = stack_.mission_output();
  metrics::LogRow row;
  row.t_us = truth.t_us;
  row.mission_state = static_cast<int>(mission.state);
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
  row.p_WB_des = mission.p_WB_des;
  row.yaw_des_rad = mission.yaw_des_rad;
  row.pid_offset_m = mission.pid_offset_m;
  row.in_contact = mission.in_contact;
  row.aligned = mission.aligned;
  row.trajectory_active = mission.trajectory_active;
  row.fault_flags = faults_.active_flags();
  if (mission.wall_frame_valid) {
    row.p_SB_feedback = mission.R_WS.transpose() * (stack_.feedback_state().p_WB - mission.p_WO_c);
  }
  row.feedback_tactile = stack_.tactile_feedback_active();
  row.p_SO_des = mission.p_SO_des;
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

  if (!stack_.mission_started()) {
    // power-up: encoders zeroed at take-off, trackball driver reset (the authors' Teensy firmware
    // and trackball driver)
    sensors_.ZeroRotary(truth);
    sensors_.ZeroTrackballs();
    stack_.Arm(control::MakeApproachSetup(
        scenario_.mission, scenario_.estimator.geometry, truth.p_WB, ApproachHeading_rad(),
        Eigen::Vector2d(scenario_.wall.position_m[0], scenario_.wall.position_m[1]),
        (scenario_.wall.yaw_deg - randomization_.wall_yaw_deg) * kDegToRad));
  }
  sensors_.Update(truth, tick_, faults_.sensor_faults());
  // what the vehicle receives of the motion capture (all of it unless a mocap_dropout holds it)
  const bool mocap_link_up = !faults_.sensor_faults().mocap_body.link_down;
  const SensorReadings& onboard_readings = sensors_.latest();
  const onboard::FlightStackOutput& onboard =
      stack_.Step(tick_, onboard_readings, sensors_.updated(), mocap_link_up);
  if (flight_record_enabled_) RecordFlightTick(onboard_readings, mocap_link_up);
  if (onboard.feedback_loss == onboard::FeedbackLoss::kMocapTimeout) {
    FailFeedbackLoss(onboard.feedback_loss);
    return false;
  }
  if (onboard.planner_stepped) OnPlannerStepped();
  if (onboard.estimate_new && logging_) AppendLogRow(onboard.estimate);
  if (onboard.feedback_loss != onboard::FeedbackLoss::kNone) {
    FailFeedbackLoss(onboard.feedback_loss);
    return false;
  }
  if (!plant_.EndTick(onboard.rotor_thrust_n)) {
    Fail(plant_.divergence().reason);
    return false;
  }
  ++tick_;
  if (stack_.mission().done()) {
    // DONE is also reached by landing after an abort: only a finished path is a complete mission
    result_.mission_complete = stack_.mission().outcome() == control::MissionOutcome::kCompleted;
    finished_ = true;
    return false;
  }
  return true;
}

void Simulation::RecordFlightTick(const SensorReadings& latest, bool mocap_link_up) {
  const onboard::FlightStackOutput& out = stack_.output();
  const SensorFlags& fresh = sensors_.updated();
  const bool any_fresh = fresh.trackball[0] || fresh.joints || fresh.ee_attitude ||
                         fresh.body_imu || fresh.body_attitude || fresh.mocap_body;
  const int state = static_cast<int>(stack_.mission().state());
  if (flight_record_.empty()) {
    flight_record_ = onboard::FormatFlightRecordHeader(stack_.config(), stack_.armed_setup());
  } else if (!any_fresh && mocap_link_up == last_recorded_.mocap_link_up &&
             out.rotor_thrust_n == last_recorded_.rotor_thrust_n &&
             state == last_recorded_.mission_state) {
    return;  // the stack was stepped with nothing new and answered as before
  }
  onboard::FlightRecordTick& tick = last_recorded_;
  tick.tick = tick_;
  tick.mocap_link_up = mocap_link_up;
  tick.fresh = fresh;
  tick.latest = latest;
  tick.rotor_thrust_n = out.rotor_thrust_n;
  tick.mission_state = state;
  tick.estimate_new = out.estimate_new;
  tick.estimate_valid = out.estimate.valid;
  tick.p_SO = out.estimate.p_SO;
  tick.p_SB = out.estimate.p_SB;
  flight_record_ += onboard::FormatFlightRecordTick(tick);
}

void Simulation::OnPlannerStepped() {
  RecordMissionEvents();
  const control::MissionOutput& mission = stack_.mission_output();
  if (stack_.output().contact_started) {
    result_.t_contact_us = plant_.clock().ToMicros(tick_);
    faults_.MarkAnchor(faults::FaultAnchor::kContact, tick_);
  }
  if (mission.events.Contains(control::MissionEventType::kTrajectoryStarted)) {
    faults_.MarkAnchor(faults::FaultAnchor::kPathStart, tick_);
  }
  if (result_.t_aligned_us < 0 && mission.t_aligned_us >= 0) {
    result_.t_aligned_us = mission.t_aligned_us;
  }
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
      ValueOf(control::kApproachHeadings, scenario_.mission.approach_heading) ==
              control::ApproachHeading::kTakeoff
          ? 0.0
          : randomization_.initial_yaw_deg;
  return (scenario_.vehicle.start_yaw_deg - jitter_deg) * kDegToRad;
}

std::string Simulation::MissionOutcomeName() const {
  if (!result_.ok) return NameOf(metrics::kRunEnds, metrics::RunEnd::kSimFailed);
  const control::MissionOutcome outcome = stack_.mission().outcome();
  // an abort is the reason even when the run ends before the vehicle has landed
  if (outcome == control::MissionOutcome::kInProgress) {
    return NameOf(metrics::kRunEnds, metrics::RunEnd::kDurationElapsed);
  }
  return control::ToString(outcome);
}

RunResult Simulation::Run() {
  while (Step()) {
  }
  return Finish();
}

}  // namespace tacsim::sim
