#include "control/mission.h"

#include <algorithm>
#include <cmath>
#include <stdexcept>

#include "core/rotation.h"

namespace tacsim::control {
namespace {

// |theta| above approach_turn_deg this long starts the approach turn [s]
constexpr double kApproachTurnTriggerS = 0.25;
// the re-approach closes in once the body moved less than this per planner tick ... [m/s]
constexpr double kSettledSpeedMps = 0.05;
// ... for this long [s]
constexpr double kSettledHoldS = 0.5;

int64_t ToMicros(double t_s) { return static_cast<int64_t>(std::llround(t_s * 1e6)); }
double ToSeconds(int64_t t_us) { return 1e-6 * static_cast<double>(t_us); }

const MissionParams& Checked(const MissionParams& params) {
  const std::string error = CheckMissionParams(params);
  if (!error.empty()) throw std::invalid_argument(error);
  return params;
}

YawAlignerParams AlignerParams(const MissionParams& p) {
  YawAlignerParams a;
  a.band_rad = p.align_band_deg * kDegToRad;
  a.rate_radps = p.align_rate_dps * kDegToRad;
  a.period_s = 1.0 / p.planner_rate_hz;
  return a;
}

Eigen::Matrix3d BodyRotation(const MocapSample& body) {
  return body.q_W.normalized().toRotationMatrix();
}

// horizontal unit vector, or fallback when v has no horizontal part
Eigen::Vector3d Horizontal(const Eigen::Vector3d& v, const Eigen::Vector3d& fallback) {
  const Eigen::Vector3d h(v.x(), v.y(), 0.0);
  const double norm = h.norm();
  return norm > 1e-9 ? Eigen::Vector3d(h / norm) : fallback;
}

}  // namespace

Mission::Mission(const MissionParams& params, const EeGeometry& geometry)
    : params_(Checked(params)),
      geometry_(geometry),
      period_s_(1.0 / params.planner_rate_hz),
      trajectory_(params.trajectory),
      detector_(ContactDetectorParams::FromMission(params)),
      aligner_(AlignerParams(params)),
      pid_(DistancePidParams::FromMission(params)) {}

void Mission::Reset(const MissionSetup& setup, const MissionInputs& initial) {
  armed_ = true;
  stepped_ = false;
  tilt_initialized_ = false;
  tilt_rv_.setZero();
  last_t_us_ = initial.t_us;
  p_WB_start_ = initial.body.p_W;
  approach_yaw_rad_ = setup.approach_yaw_rad.value_or(YawOf(BodyRotation(initial.body)));
  p_WB_hover_ = p_WB_start_ + Eigen::Vector3d(0.0, 0.0, params_.takeoff_altitude_m);
  p_WB_approach_target_ =
      BodyFromTcp(geometry_, setup.p_WO_approach_target, Rz(approach_yaw_rad_), 0.0, 0.0);

  state_ = MissionState::kIdle;
  abort_reason_ = MissionOutcome::kInProgress;
  resume_state_ = MissionState::kAlign;
  state_entry_us_ = initial.t_us;
  gamma_des_rad_ = approach_yaw_rad_;
  yaw_rate_ff_radps_ = 0.0;
  SetFreeSetpoint(p_WB_start_, Eigen::Vector3d::Zero());
  p_SO_des_.setZero();
  normal_offset_m_ = 0.0;

  wall_ = WallFrameEstimate{};
  wall_valid_ = false;
  t_contact_us_ = -1;
  t_aligned_us_ = -1;
  gate_open_ = false;
  delay_start_us_ = 0;
  align_start_us_ = 0;
  trajectory_paused_us_ = 0;
  follow_run_start_us_ = 0;
  trajectory_time_us_ = 0;
  t_finished_us_ = -1;
  normal_bias_m_ = 0.0;
  reapproach_offset_m_ = 0.0;
  reapproach_start_m_ = 0.0;
  move_start_W_ = p_WB_start_;
  turn_phase_ = TurnPhase::kNone;
  turn_phase_start_us_ = 0;
  p_WE_pivot_.setZero();
  p_WB_line_.setZero();
  turn_direction_ = 0.0;
  turn_start_gamma_rad_ = 0.0;
  lateral_push_sum_m_ = 0.0;
  lateral_push_samples_ = 0;
  release_ticks_ = 0;
  trigger_ticks_ = 0;
  reapproach_settled_ = false;
  settle_ticks_ = 0;
  p_WB_previous_ = p_WB_start_;
  depart_direction_W_ = Rz(approach_yaw_rad_) * Eigen::Vector3d::UnitY();

  detector_.Reset(initial.trackball);
  aligner_.Reset(approach_yaw_rad_);
  pid_.Reset();
  output_ = MissionOutput{};
  FillOutput(initial.t_us);
}

MissionOutput Mission::Step(const MissionInputs& in) {
  if (!armed_) throw std::logic_error("Mission::Step called before Mission::Reset");
  if (stepped_ && in.t_us <= last_t_us_) {
    throw std::invalid_argument("Mission::Step: t_us must increase");
  }
  stepped_ = true;
  last_t_us_ = in.t_us;
  output_.events.Clear();
  v_WB_ff_mps_.setZero();
  yaw_rate_ff_radps_ = 0.0;
  pid_.ObserveJoint(in.joint);
  ObserveTilt(in.body);

  switch (state_) {
    case MissionState::kIdle:
      Transition(MissionState::kTakeoff, in.t_us);
      TickTakeoff(in);
      break;
    case MissionState::kTakeoff:
      TickTakeoff(in);
      break;
    case MissionState::kApproach:
      TickApproach(in);
      break;
    case MissionState::kContact:
      // CONTACT lasts one tick; the alignment starts on the next
      Transition(MissionState::kAlign, in.t_us);
      TickAlign(in);
      break;
    case MissionState::kAlign:
      TickAlign(in);
      break;
    case MissionState::kFollow:
      TickFollow(in);
      break;
    case MissionState::kLostContact:
      TickLostContact(in);
      break;
    case MissionState::kDepart:
      TickDepart(in);
      break;
    case MissionState::kLand:
      TickLand(in);
      break;
    case MissionState::kDone:
      break;
  }
  FillOutput(in.t_us);
  return output_;
}

MissionOutcome Mission::outcome() const {
  if (abort_reason_ != MissionOutcome::kInProgress) return abort_reason_;
  return done() ? MissionOutcome::kCompleted : MissionOutcome::kInProgress;
}

bool Mission::ContactStartedThisTick() const {
  return output_.events.Contains(MissionEventType::kContactDetected);
}

void Mission::Transition(MissionState to, int64_t t_us) {
  MissionEvent event;
  event.t_us = t_us;
  event.type = MissionEventType::kStateChanged;
  event.from = state_;
  event.to = to;
  output_.events.Push(event);
  state_ = to;
  state_entry_us_ = t_us;
}

void Mission::Emit(MissionEventType type, int64_t t_us) {
  MissionEvent event;
  event.t_us = t_us;
  event.type = type;
  event.from = state_;
  event.to = state_;
  output_.events.Push(event);
}

// --- free flight -------------------------------------------------------------------------------

void Mission::TickTakeoff(const MissionInputs& in) {
  const double elapsed_s = ToSeconds(in.t_us - state_entry_us_);
  const double climb_s = params_.takeoff_altitude_m / params_.takeoff_speed_mps;
  const double climb_m =
      std::min(params_.takeoff_altitude_m, params_.takeoff_speed_mps * elapsed_s);
  const Eigen::Vector3d v_ff(0.0, 0.0, elapsed_s < climb_s ? params_.takeoff_speed_mps : 0.0);
  gamma_des_rad_ = approach_yaw_rad_;
  SetFreeSetpoint(p_WB_start_ + Eigen::Vector3d(0.0, 0.0, climb_m), v_ff);
  if (elapsed_s >= climb_s + params_.takeoff_hover_s) {
    Transition(MissionState::kApproach, in.t_us);
    // the driver's setZero: trackball displacement counts from the start of the approach
    detector_.Reset(in.trackball);
  }
}

void Mission::TickApproach(const MissionInputs& in) {
  if (turn_phase_ != TurnPhase::kNone) {
    TickApproachTurn(in);
    return;
  }
  const double elapsed_s = ToSeconds(in.t_us - state_entry_us_);
  const Eigen::Vector3d delta = p_WB_approach_target_ - p_WB_hover_;
  const double distance_m = delta.norm();
  const Eigen::Vector3d direction =
      distance_m > 1e-9 ? Eigen::Vector3d(delta / distance_m) : Eigen::Vector3d::Zero();
  // a fast part, then the last approach_final_m slowly
  const double final_m = std::min(params_.approach_final_m, distance_m);
  const double fast_s = (distance_m - final_m) / params_.approach_speed_mps;
  const double ramp_s = fast_s + final_m / params_.approach_final_speed_mps;
  const bool in_fast = elapsed_s < fast_s;
  const double speed_mps = in_fast ? params_.approach_speed_mps : params_.approach_final_speed_mps;
  const double s_m =
      in_fast ? params_.approach_speed_mps * elapsed_s
              : std::min(distance_m, distance_m - final_m +
                                         params_.approach_final_speed_mps * (elapsed_s - fast_s));
  gamma_des_rad_ = approach_yaw_rad_;
  SetFreeSetpoint(p_WB_hover_ + s_m * direction, elapsed_s < ramp_s
                                                     ? Eigen::Vector3d(speed_mps * direction)
                                                     : Eigen::Vector3d::Zero());

  if (detector_.Update(in.t_us, in.joint, in.trackball) == ContactEvent::kStableContact) {
    EnterContact(in);
    return;
  }
  // the plate turned far and stays there (not the swing of a first touch): a wall at a large
  // angle, where pressing on would bring a rotor to it
  const bool turned = params_.approach_turn_deg > 0.0 && std::isfinite(in.joint.theta_rad) &&
                      std::abs(in.joint.theta_rad) > params_.approach_turn_deg * kDegToRad;
  trigger_ticks_ = turned ? trigger_ticks_ + 1 : 0;
  if (trigger_ticks_ * period_s_ >= kApproachTurnTriggerS) {
    StartApproachTurn(in);
    return;
  }
  if (elapsed_s > ramp_s + params_.approach_timeout_s) {
    // back along the line of sight: +y_B at the approach yaw
    Abort(MissionEventType::kApproachTimeout, MissionOutcome::kApproachTimeout, in.t_us,
          Rz(approach_yaw_rad_) * Eigen::Vector3d::UnitY());
  }
}

void Mission::StartApproachTurn(const MissionInputs& in) {
  Emit(MissionEventType::kApproachTurn, in.t_us);
  trigger_ticks_ = 0;
  turn_phase_ = TurnPhase::kProbe;
  turn_phase_start_us_ = in.t_us;
  lateral_push_sum_m_ = 0.0;
  lateral_push_samples_ = 0;
  p_WB_line_ = p_WB_des_;
  // stop where the vehicle is: the setpoint ran ahead of it into the wall
  SetFreeSetpoint(in.body.p_W, Eigen::Vector3d::Zero());
}

void Mission::TickApproachTurn(const MissionInputs& in) {
  const Eigen::Matrix3d R_WB = BodyRotation(in.body);
  if (turn_phase_ == TurnPhase::kProbe) {
    // the wall pushes the body along its outward normal: the sideways part (x_B) shows which
    // way the wall is turned, whatever the passive plate did when it met the wall at a large
    // angle (above ~26 deg the first ball's force swings it the wrong way, to its stop)
    // (measured from the approach line: the first push happened before the stop)
    lateral_push_sum_m_ += (Rz(approach_yaw_rad_).transpose() * (in.body.p_W - p_WB_line_)).x();
    ++lateral_push_samples_;
    SetFreeSetpoint(p_WB_des_, Eigen::Vector3d::Zero());
    if (in.t_us - turn_phase_start_us_ < ToMicros(params_.approach_turn_probe_s)) return;
    const double push_m = lateral_push_sum_m_ / std::max(1, lateral_push_samples_);
    // a push along +x_B comes from a wall whose normal leans to +x_B: turn clockwise to face it
    turn_direction_ = std::abs(push_m) > params_.approach_turn_push_m
                          ? (push_m > 0.0 ? -1.0 : 1.0)
                          : (in.joint.theta_rad > 0.0 ? 1.0 : -1.0);
    turn_phase_ = TurnPhase::kTurn;
    turn_phase_start_us_ = in.t_us;
    turn_start_gamma_rad_ = gamma_des_rad_;
    release_ticks_ = 0;
    p_WE_pivot_ = in.body.p_W + R_WB * PivotInBody(geometry_, in.joint.d_m);
    return;
  }
  // pivot the body about E, which keeps the plate where it touches the wall
  const double step_rad = turn_direction_ * params_.approach_turn_rate_dps * kDegToRad * period_s_;
  gamma_des_rad_ += step_rad;
  const Eigen::Vector3d p_WB_des = p_WE_pivot_ - Rz(gamma_des_rad_) * PivotInBody(geometry_, 0.0);
  SetFreeSetpoint(p_WB_des, Eigen::Vector3d::Zero());
  yaw_rate_ff_radps_ = step_rad / period_s_;
  v_WB_ff_mps_ = yaw_rate_ff_radps_ * Eigen::Vector3d::UnitZ().cross(p_WB_des - p_WE_pivot_);
  // release once the plate lies flat on a wall nearly ahead for a while (a plate swinging
  // through zero from its wrong-way stop passes faster)
  const bool small = std::abs(in.joint.theta_rad) < params_.approach_turn_release_deg * kDegToRad;
  release_ticks_ = small ? release_ticks_ + 1 : 0;
  if (release_ticks_ * period_s_ >= 0.5) {
    RestartApproach(in);
    return;
  }
  if (std::abs(gamma_des_rad_ - turn_start_gamma_rad_) >
      params_.approach_turn_max_deg * kDegToRad) {
    Abort(MissionEventType::kApproachTimeout, MissionOutcome::kApproachTimeout, in.t_us,
          Rz(gamma_des_rad_) * Eigen::Vector3d::UnitY());
  }
}

void Mission::RestartApproach(const MissionInputs& in) {
  turn_phase_ = TurnPhase::kNone;
  yaw_rate_ff_radps_ = 0.0;
  v_WB_ff_mps_.setZero();
  approach_yaw_rad_ = gamma_des_rad_;
  // the new line of sight from the plate that touches the wall: approach_depth_m behind it
  const Eigen::Matrix3d R_W_des = Rz(gamma_des_rad_);
  const Eigen::Vector3d p_WO_touch =
      p_WE_pivot_ + R_W_des * (TcpInBody(geometry_, 0.0, 0.0) - PivotInBody(geometry_, 0.0));
  const Eigen::Vector3d u_W = R_W_des * -Eigen::Vector3d::UnitY();
  p_WB_hover_ = p_WB_des_;
  p_WB_approach_target_ =
      BodyFromTcp(geometry_, p_WO_touch + params_.approach_depth_m * u_W, R_W_des, 0.0, 0.0);
  state_entry_us_ = in.t_us;
  // the driver's setZero again: the turn rolled the ball
  detector_.Reset(in.trackball);
}

void Mission::TickDepart(const MissionInputs& in) {
  const double elapsed_s = ToSeconds(in.t_us - state_entry_us_);
  const double ramp_s = params_.depart_distance_m / params_.depart_speed_mps;
  const double s_m = std::min(params_.depart_distance_m, params_.depart_speed_mps * elapsed_s);
  SetFreeSetpoint(move_start_W_ + s_m * depart_direction_W_,
                  elapsed_s < ramp_s
                      ? Eigen::Vector3d(params_.depart_speed_mps * depart_direction_W_)
                      : Eigen::Vector3d::Zero());
  if (elapsed_s >= ramp_s + params_.depart_hold_s) EnterLand(in.t_us);
}

void Mission::TickLand(const MissionInputs& in) {
  const double elapsed_s = ToSeconds(in.t_us - state_entry_us_);
  const double ground_z = p_WB_start_.z();
  const double height_m = std::max(0.0, move_start_W_.z() - ground_z);
  const double ramp_s = height_m / params_.land_speed_mps;
  const double drop_m = std::min(height_m, params_.land_speed_mps * elapsed_s);
  SetFreeSetpoint(move_start_W_ - Eigen::Vector3d(0.0, 0.0, drop_m),
                  elapsed_s < ramp_s ? Eigen::Vector3d(0.0, 0.0, -params_.land_speed_mps)
                                     : Eigen::Vector3d::Zero());
  if (elapsed_s >= ramp_s + params_.land_settle_s) Transition(MissionState::kDone, in.t_us);
}

void Mission::EnterDepart(int64_t t_us, const Eigen::Vector3d& direction_W) {
  Transition(MissionState::kDepart, t_us);
  move_start_W_ = p_WB_des_;
  depart_direction_W_ = Horizontal(direction_W, Rz(gamma_des_rad_) * Eigen::Vector3d::UnitY());
  v_WB_ff_mps_.setZero();
  yaw_rate_ff_radps_ = 0.0;
}

void Mission::Abort(MissionEventType event, MissionOutcome outcome, int64_t t_us,
                    const Eigen::Vector3d& direction_W) {
  Emit(event, t_us);
  if (abort_reason_ == MissionOutcome::kInProgress) abort_reason_ = outcome;
  EnterDepart(t_us, direction_W);
}

void Mission::EnterLand(int64_t t_us) {
  Transition(MissionState::kLand, t_us);
  move_start_W_ = p_WB_des_;
}

// --- contact -----------------------------------------------------------------------------------

void Mission::EnterContact(const MissionInputs& in) {
  const Eigen::Matrix3d R_WB = BodyRotation(in.body);
  t_contact_us_ = in.t_us;
  wall_ = EstimateWallFrame(geometry_, in.body.p_W, R_WB, in.joint.d_m, in.joint.theta_rad);
  wall_valid_ = true;
  Emit(MissionEventType::kContactDetected, in.t_us);
  Transition(MissionState::kContact, in.t_us);

  // gamma_des(t_c): paper = mocap yaw, unwrapped next to the approach yaw so it stays continuous
  const bool from_mocap = params_.alignment && !params_.align_initial_yaw_compat;
  gamma_des_rad_ = from_mocap ? approach_yaw_rad_ + WrapAngle(YawOf(R_WB) - approach_yaw_rad_)
                              : approach_yaw_rad_;
  aligner_.Reset(gamma_des_rad_);
  pid_.Reset();
  pid_.ObserveJoint(in.joint);
  gate_open_ = false;
  align_start_us_ = in.t_us;
  normal_bias_m_ = 0.0;
  trajectory_paused_us_ = 0;
  trajectory_time_us_ = 0;
  t_finished_us_ = -1;
  SetContactSetpoint(trajectory_.Sample(0.0), normal_bias_m_, 0.0);
}

void Mission::OpenGate(int64_t t_us) {
  gate_open_ = true;
  if (t_aligned_us_ < 0) t_aligned_us_ = t_us;
  delay_start_us_ = t_us;
  Emit(MissionEventType::kAligned, t_us);
}

void Mission::TickAlign(const MissionInputs& in) {
  if (detector_.Update(in.t_us, in.joint, in.trackball) == ContactEvent::kContactLost) {
    EnterLostContact(in, MissionState::kAlign);
    return;
  }
  const double theta_rad = in.joint.theta_rad;
  double increment_rad = 0.0;
  if (params_.alignment) {
    aligner_.Step(theta_rad);
    increment_rad = aligner_.last_increment_rad();
    gamma_des_rad_ = aligner_.gamma_des_rad();
  }
  if (!gate_open_ &&
      (!params_.alignment || std::abs(theta_rad) < params_.align_gate_deg * kDegToRad)) {
    OpenGate(in.t_us);
  }
  if (gate_open_ && params_.distance_control) pid_.Update();

  if (gate_open_ && in.t_us - delay_start_us_ >= ToMicros(params_.trajectory_delay_s)) {
    EnterFollow(in.t_us);
  } else if (!gate_open_ && in.t_us - align_start_us_ > ToMicros(params_.align_timeout_s)) {
    SetContactSetpoint(trajectory_.Sample(0.0), normal_bias_m_ + PidOffset(), 0.0);
    Abort(MissionEventType::kAlignTimeout, MissionOutcome::kAlignTimeout, in.t_us,
          wall_.R_WS * Eigen::Vector3d::UnitY());
    return;
  }
  trajectory_time_us_ = TrajectoryTimeUs(in.t_us);
  SetContactSetpoint(trajectory_.Sample(ToSeconds(trajectory_time_us_)),
                     normal_bias_m_ + PidOffset(), increment_rad);
}

void Mission::EnterFollow(int64_t t_us) {
  Transition(MissionState::kFollow, t_us);
  follow_run_start_us_ = t_us;
  // FOLLOW is entered from ALIGN once; after a loss it resumes through TickLostContact
  Emit(MissionEventType::kTrajectoryStarted, t_us);
}

void Mission::TickFollow(const MissionInputs& in) {
  if (detector_.Update(in.t_us, in.joint, in.trackball) == ContactEvent::kContactLost) {
    EnterLostContact(in, MissionState::kFollow);
    return;
  }
  double increment_rad = 0.0;
  if (params_.alignment) {
    aligner_.Step(in.joint.theta_rad);
    increment_rad = aligner_.last_increment_rad();
    gamma_des_rad_ = aligner_.gamma_des_rad();
  }
  if (params_.distance_control) pid_.Update();
  trajectory_time_us_ = TrajectoryTimeUs(in.t_us);
  const TrajectorySample sample = trajectory_.Sample(ToSeconds(trajectory_time_us_));
  SetContactSetpoint(sample, normal_bias_m_ + PidOffset(), increment_rad);
  if (!sample.finished) return;
  if (t_finished_us_ < 0) {
    t_finished_us_ = in.t_us;
    Emit(MissionEventType::kTrajectoryFinished, in.t_us);
  }
  // stay pressed at the end point so the vehicle catches up before it backs off
  if (in.t_us - t_finished_us_ >= ToMicros(params_.trajectory_end_hold_s)) {
    EnterDepart(in.t_us, wall_.R_WS * Eigen::Vector3d::UnitY());
  }
}

void Mission::EnterLostContact(const MissionInputs& in, MissionState from) {
  Emit(MissionEventType::kContactLost, in.t_us);
  Transition(MissionState::kLostContact, in.t_us);
  resume_state_ = from;
  // freeze the path at the last commanded point
  trajectory_paused_us_ = trajectory_time_us_;
  pid_.Reset();
  pid_.ObserveJoint(in.joint);
  TrajectorySample held = trajectory_.Sample(ToSeconds(trajectory_time_us_));
  held.v_SO_mps.setZero();
  // the wall was at the setpoint's offset; the re-approach starts where the TCP is now (a push
  // may have moved it far off), at least reapproach_backoff_m in front of that, so the position
  // loop never flies the vehicle back into the wall at full speed
  reapproach_start_m_ = normal_offset_m_;
  reapproach_settled_ = false;
  settle_ticks_ = 0;
  // theta = 0 when the body yaw equals the wall frame's (R_WO = R_WB Rz(theta))
  reapproach_yaw_target_rad_ = params_.reapproach_face_wall && params_.alignment
                                   ? gamma_des_rad_ + WrapAngle(wall_.yaw_WS_rad - gamma_des_rad_)
                                   : gamma_des_rad_;
  p_WB_previous_ = in.body.p_W;
  const double tcp_offset_m = TcpOffsetFromHeld(in, held);
  reapproach_offset_m_ =
      std::isfinite(tcp_offset_m)
          ? std::max(tcp_offset_m, reapproach_start_m_ + params_.reapproach_backoff_m)
          : reapproach_start_m_ + params_.reapproach_backoff_m;
  SetContactSetpoint(held, reapproach_offset_m_, 0.0);
}

double Mission::TcpOffsetFromHeld(const MissionInputs& in, const TrajectorySample& held) const {
  const Eigen::Matrix3d R_WB = BodyRotation(in.body);
  const Eigen::Vector3d p_WO_now =
      in.body.p_W + R_WB * TcpInBody(geometry_, in.joint.d_m, in.joint.theta_rad);
  const Eigen::Vector3d p_WO_held = wall_.p_WO_c + wall_.R_WS * held.p_SO_m;
  return (wall_.R_WS.transpose() * (p_WO_now - p_WO_held)).y();
}

void Mission::TickLostContact(const MissionInputs& in) {
  TrajectorySample held = trajectory_.Sample(ToSeconds(trajectory_time_us_));
  held.v_SO_mps.setZero();
  if (detector_.Update(in.t_us, in.joint, in.trackball) == ContactEvent::kContactRegained) {
    Emit(MissionEventType::kContactRegained, in.t_us);
    // the wall is where the TCP touches it now (the setpoint ran ahead of the body while the
    // spring took up the contact): that depth is kept for the rest of the path
    const double touch_offset_m = TcpOffsetFromHeld(in, held);
    normal_bias_m_ = std::isfinite(touch_offset_m) ? touch_offset_m : reapproach_offset_m_;
    aligner_.Reset(gamma_des_rad_);  // the yaw law goes on from the heading that faced the wall
    Transition(resume_state_, in.t_us);
    if (resume_state_ == MissionState::kFollow) {
      follow_run_start_us_ = in.t_us;
    } else {
      align_start_us_ = in.t_us;
      delay_start_us_ = in.t_us;
    }
    SetContactSetpoint(held, normal_bias_m_, 0.0);
    return;
  }
  // a push stores its force in the position loop's integrator; when it ends the vehicle shoots
  // back past its setpoint: close in only once it has settled where it is held
  if (!reapproach_settled_) {
    // turn toward the wall while holding, pivoting about the TCP (no contact: nothing to push)
    const double max_step_rad = params_.approach_turn_rate_dps * kDegToRad * period_s_;
    const double step_rad =
        std::clamp(reapproach_yaw_target_rad_ - gamma_des_rad_, -max_step_rad, max_step_rad);
    gamma_des_rad_ += step_rad;
    const double speed_mps = (in.body.p_W - p_WB_previous_).norm() / period_s_;
    const bool facing = std::abs(reapproach_yaw_target_rad_ - gamma_des_rad_) < 1e-9;
    settle_ticks_ = speed_mps < kSettledSpeedMps && facing ? settle_ticks_ + 1 : 0;
    p_WB_previous_ = in.body.p_W;
    reapproach_settled_ = settle_ticks_ * period_s_ >= kSettledHoldS;
    SetContactSetpoint(held, reapproach_offset_m_, step_rad);
    return;
  }
  // fast while farther than the back-off from the last contact, then at the re-approach speed
  const bool far = reapproach_offset_m_ > reapproach_start_m_ + params_.reapproach_backoff_m;
  const double speed_mps = far ? params_.reapproach_fast_mps : params_.reapproach_speed_mps;
  reapproach_offset_m_ -= speed_mps * period_s_;
  if (reapproach_start_m_ - reapproach_offset_m_ > params_.reapproach_max_m) {
    Abort(MissionEventType::kRecoveryFailed, MissionOutcome::kRecoveryFailed, in.t_us,
          wall_.R_WS * Eigen::Vector3d::UnitY());
    return;
  }
  SetContactSetpoint(held, reapproach_offset_m_, 0.0);
  v_WB_ff_mps_ = -speed_mps * (wall_.R_WS * Eigen::Vector3d::UnitY());
}

int64_t Mission::TrajectoryTimeUs(int64_t t_us) const {
  if (state_ != MissionState::kFollow) return trajectory_paused_us_;
  return trajectory_paused_us_ + (t_us - follow_run_start_us_);
}

double Mission::PidOffset() const { return params_.distance_control ? pid_.offset_m() : 0.0; }

void Mission::SetContactSetpoint(const TrajectorySample& sample, double normal_offset_m,
                                 double yaw_increment_rad) {
  normal_offset_m_ = normal_offset_m;
  p_SO_des_ = sample.p_SO_m;
  const Eigen::Vector3d p_SO_cmd = sample.p_SO_m + Eigen::Vector3d(0.0, normal_offset_m, 0.0);
  p_WO_des_ = wall_.p_WO_c + wall_.R_WS * p_SO_cmd;
  // IK with theta_des = 0 and d = d_des: the body pivots about the TCP as gamma_des changes
  p_WB_des_ = BodyFromTcp(geometry_, p_WO_des_, DesiredAttitude(), params_.d_setpoint_m, 0.0);
  yaw_rate_ff_radps_ = yaw_increment_rad / period_s_;
  // the path's velocity is fed forward only while it runs (ALIGN holds the start point)
  const Eigen::Vector3d v_SO_ff =
      state_ == MissionState::kFollow ? sample.v_SO_mps : Eigen::Vector3d::Zero();
  v_WB_ff_mps_ = wall_.R_WS * v_SO_ff +
                 yaw_rate_ff_radps_ * Eigen::Vector3d::UnitZ().cross(p_WB_des_ - p_WO_des_);
}

void Mission::ObserveTilt(const MocapSample& body) {
  // tilt = the body attitude with its heading removed, as a rotation vector (small angles)
  const Eigen::Matrix3d R_WB = body.q_W.toRotationMatrix();
  const Eigen::AngleAxisd tilt(Rz(-YawOf(R_WB)) * R_WB);
  const Eigen::Vector3d tilt_rv = tilt.angle() * tilt.axis();
  if (!tilt_initialized_) {
    tilt_rv_ = tilt_rv;
    tilt_initialized_ = true;
    return;
  }
  const double alpha = 1.0 - std::exp(-period_s_ / std::max(params_.ik_tilt_filter_s, 1e-6));
  tilt_rv_ += alpha * (tilt_rv - tilt_rv_);
}

Eigen::Matrix3d Mission::DesiredAttitude() const {
  if (!params_.ik_use_tilt || tilt_rv_.norm() < 1e-12) return Rz(gamma_des_rad_);
  return Rz(gamma_des_rad_) * Eigen::AngleAxisd(tilt_rv_.norm(), tilt_rv_.normalized()).matrix();
}

void Mission::SetFreeSetpoint(const Eigen::Vector3d& p_WB_des, const Eigen::Vector3d& v_WB_ff_mps) {
  p_WB_des_ = p_WB_des;
  v_WB_ff_mps_ = v_WB_ff_mps;
  p_WO_des_ = p_WB_des + Rz(gamma_des_rad_) * TcpInBody(geometry_, 0.0, 0.0);
}

void Mission::FillOutput(int64_t t_us) {
  MissionOutput& out = output_;
  out.t_us = t_us;
  out.state = state_;
  out.p_WB_des = p_WB_des_;
  out.yaw_des_rad = WrapAngle(gamma_des_rad_);
  out.v_WB_ff_mps = v_WB_ff_mps_;
  out.yaw_rate_ff_radps = yaw_rate_ff_radps_;
  out.in_contact = state_ == MissionState::kContact || state_ == MissionState::kAlign ||
                   state_ == MissionState::kFollow;
  out.aligned = gate_open_;
  out.trajectory_active = state_ == MissionState::kFollow;
  out.odometry_valid = out.in_contact;
  out.wall_frame_valid = wall_valid_;
  out.t_contact_us = t_contact_us_;
  out.t_aligned_us = t_aligned_us_;
  out.R_WS = wall_.R_WS;
  out.p_WO_c = wall_.p_WO_c;
  out.yaw_WS_rad = wall_.yaw_WS_rad;
  out.trajectory_time_s = ToSeconds(trajectory_time_us_);
  out.p_SO_des = p_SO_des_;
  out.p_WO_des = p_WO_des_;
  out.pid_offset_m = PidOffset();
  out.normal_offset_m = normal_offset_m_;
}

// --- setup helper ------------------------------------------------------------------------------

MissionSetup MakeApproachSetup(const MissionParams& params, const EeGeometry& geometry,
                               const Eigen::Vector3d& p_WB_start, double approach_yaw_rad,
                               const Eigen::Vector2d& p_W_wall_point_m,
                               double expected_wall_yaw_rad) {
  const Eigen::Matrix3d R_WB = Rz(approach_yaw_rad);
  const Eigen::Vector3d p_WB_hover =
      p_WB_start + Eigen::Vector3d(0.0, 0.0, params.takeoff_altitude_m);
  const Eigen::Vector3d p_WO_hover = p_WB_hover + R_WB * TcpInBody(geometry, 0.0, 0.0);
  // outward wall normal (toward the UAV) and the EE's line of sight
  const Eigen::Vector3d n_W(std::sin(expected_wall_yaw_rad), -std::cos(expected_wall_yaw_rad), 0.0);
  Eigen::Vector3d u_W = R_WB * -Eigen::Vector3d::UnitY();
  double n_dot_u = n_W.dot(u_W);
  if (n_dot_u > -0.1) {
    u_W = -n_W;
    n_dot_u = -1.0;
  }
  const Eigen::Vector3d q_W(p_W_wall_point_m.x(), p_W_wall_point_m.y(), p_WO_hover.z());
  const double hit_m = n_W.dot(q_W - p_WO_hover) / n_dot_u;
  MissionSetup setup;
  setup.p_WO_approach_target = p_WO_hover + (hit_m + params.approach_depth_m / -n_dot_u) * u_W;
  setup.approach_yaw_rad = approach_yaw_rad;
  return setup;
}

}  // namespace tacsim::control
