#include "control/mission.h"

#include <algorithm>
#include <cmath>
#include <stdexcept>

#include "control/mission_rules.h"
#include "control/turn_clearance.h"
#include "core/rotation.h"

namespace tacsim::control {
namespace {

// |theta| growth in the approach turn below this is the plate's jitter, not the turn [rad]
constexpr double kTurnGrowthNoiseRad = 0.5 * kDegToRad;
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

Mission::Mission(const MissionParams& params, const EeGeometry& geometry,
                 const VehicleOutline& outline)
    : params_(Checked(params)),
      geometry_(geometry),
      outline_(outline),
      turn_max_rad_(params.approach_turn_max_deg > 0.0
                        ? params.approach_turn_max_deg * kDegToRad
                        : ClearanceLimitTheta(outline, geometry, 0.0, 0.0)),
      period_s_(1.0 / params.planner_rate_hz),
      trajectory_(params.trajectory),
      detector_(ToContactDetectorParams(params)),
      aligner_(ToYawAlignerParams(params)),
      pid_(ToDistancePidParams(params)) {}

void Mission::Reset(const MissionSetup& setup, const MissionInputs& initial) {
  // everything back to its default first, then what this setup and the initial sample define
  s_ = State{};
  s_.armed = true;
  s_.last_t_us = initial.t_us;
  s_.p_WB_start = initial.body.p_W;
  s_.approach_yaw_rad = setup.approach_yaw_rad.value_or(YawOf(BodyRotation(initial.body)));
  s_.p_WB_hover = s_.p_WB_start + Eigen::Vector3d(0.0, 0.0, params_.takeoff_altitude_m);
  s_.p_WB_approach_target =
      BodyFromTcp(geometry_, setup.p_WO_approach_target, Rz(s_.approach_yaw_rad), 0.0, 0.0);
  s_.state_entry_us = initial.t_us;
  s_.gamma_des_rad = s_.approach_yaw_rad;
  SetFreeSetpoint(s_.p_WB_start, Eigen::Vector3d::Zero());
  s_.move_start_W = s_.p_WB_start;
  s_.p_WB_previous = s_.p_WB_start;
  s_.depart_direction_W = Rz(s_.approach_yaw_rad) * Eigen::Vector3d::UnitY();

  detector_.Reset(initial.trackball);
  aligner_.Reset(s_.approach_yaw_rad);
  pid_.Reset();
  FillOutput(initial.t_us);
}

MissionOutput Mission::Step(const MissionInputs& in) {
  if (!s_.armed) throw std::logic_error("Mission::Step called before Mission::Reset");
  if (s_.stepped && in.t_us <= s_.last_t_us) {
    throw std::invalid_argument("Mission::Step: t_us must increase");
  }
  s_.stepped = true;
  s_.last_t_us = in.t_us;
  s_.output.events.Clear();
  s_.v_WB_ff_mps.setZero();
  s_.yaw_rate_ff_radps = 0.0;
  pid_.ObserveJoint(in.joint);
  ObserveTilt(in.body);

  switch (s_.state) {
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
  return s_.output;
}

MissionOutcome Mission::outcome() const {
  if (s_.abort_reason != MissionOutcome::kInProgress) return s_.abort_reason;
  return done() ? MissionOutcome::kCompleted : MissionOutcome::kInProgress;
}

bool Mission::ContactStartedThisTick() const {
  return s_.output.events.Contains(MissionEventType::kContactDetected);
}

void Mission::Transition(MissionState to, int64_t t_us) {
  MissionEvent event;
  event.t_us = t_us;
  event.type = MissionEventType::kStateChanged;
  event.from = s_.state;
  event.to = to;
  s_.output.events.Push(event);
  s_.state = to;
  s_.state_entry_us = t_us;
}

void Mission::Emit(MissionEventType type, int64_t t_us) {
  MissionEvent event;
  event.t_us = t_us;
  event.type = type;
  event.from = s_.state;
  event.to = s_.state;
  s_.output.events.Push(event);
}

// --- free flight -------------------------------------------------------------------------------

void Mission::TickTakeoff(const MissionInputs& in) {
  const double elapsed_s = ToSeconds(in.t_us - s_.state_entry_us);
  const double climb_s = params_.takeoff_altitude_m / params_.takeoff_speed_mps;
  const double climb_m =
      std::min(params_.takeoff_altitude_m, params_.takeoff_speed_mps * elapsed_s);
  const Eigen::Vector3d v_ff(0.0, 0.0, elapsed_s < climb_s ? params_.takeoff_speed_mps : 0.0);
  s_.gamma_des_rad = s_.approach_yaw_rad;
  SetFreeSetpoint(s_.p_WB_start + Eigen::Vector3d(0.0, 0.0, climb_m), v_ff);
  if (elapsed_s >= climb_s + params_.takeoff_hover_s) {
    Transition(MissionState::kApproach, in.t_us);
    // the driver's setZero: trackball displacement counts from the start of the approach
    detector_.Reset(in.trackball);
  }
}

void Mission::TickApproach(const MissionInputs& in) {
  if (s_.turn_phase != TurnPhase::kNone) {
    TickApproachTurn(in);
    return;
  }
  const double elapsed_s = ToSeconds(in.t_us - s_.state_entry_us);
  const Eigen::Vector3d delta = s_.p_WB_approach_target - s_.p_WB_hover;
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
  s_.gamma_des_rad = s_.approach_yaw_rad;
  SetFreeSetpoint(s_.p_WB_hover + s_m * direction, elapsed_s < ramp_s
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
  s_.trigger_ticks = turned ? s_.trigger_ticks + 1 : 0;
  if (s_.trigger_ticks * period_s_ >= kApproachTurnTriggerS) {
    StartApproachTurn(in);
    return;
  }
  if (elapsed_s > ramp_s + params_.approach_timeout_s) {
    // back along the line of sight: +y_B at the approach yaw
    Abort(MissionEventType::kApproachTimeout, MissionOutcome::kApproachTimeout, in.t_us,
          Rz(s_.approach_yaw_rad) * Eigen::Vector3d::UnitY());
  }
}

void Mission::StartApproachTurn(const MissionInputs& in) {
  Emit(MissionEventType::kApproachTurn, in.t_us);
  s_.trigger_ticks = 0;
  s_.turn_phase = TurnPhase::kProbe;
  s_.turn_phase_start_us = in.t_us;
  s_.lateral_push_sum_m = 0.0;
  s_.lateral_push_samples = 0;
  s_.p_WB_line = s_.p_WB_des;
  // stop where the vehicle is: the setpoint ran ahead of it into the wall
  SetFreeSetpoint(in.body.p_W, Eigen::Vector3d::Zero());
}

void Mission::TickApproachTurn(const MissionInputs& in) {
  const Eigen::Matrix3d R_WB = BodyRotation(in.body);
  if (s_.turn_phase == TurnPhase::kProbe) {
    // the wall pushes the body along its outward normal: the sideways part (x_B) shows which
    // way the wall is turned, whatever the passive plate did when it met the wall at a large
    // angle (above ~26 deg the first ball's force swings it the wrong way, to its stop)
    // (measured from the approach line: the first push happened before the stop)
    s_.lateral_push_sum_m +=
        (Rz(s_.approach_yaw_rad).transpose() * (in.body.p_W - s_.p_WB_line)).x();
    ++s_.lateral_push_samples;
    SetFreeSetpoint(s_.p_WB_des, Eigen::Vector3d::Zero());
    if (in.t_us - s_.turn_phase_start_us < ToMicros(params_.approach_turn_probe_s)) return;
    const double push_m = s_.lateral_push_sum_m / std::max(1, s_.lateral_push_samples);
    // a push along +x_B comes from a wall whose normal leans to +x_B: turn clockwise to face it
    s_.turn_direction = std::abs(push_m) > params_.approach_turn_push_m
                            ? (push_m > 0.0 ? -1.0 : 1.0)
                            : (in.joint.theta_rad > 0.0 ? 1.0 : -1.0);
    s_.turn_phase = TurnPhase::kTurn;
    s_.turn_phase_start_us = in.t_us;
    s_.turn_start_gamma_rad = s_.gamma_des_rad;
    s_.turn_theta_ref_rad = in.joint.theta_rad;
    s_.turn_reversals = 0;
    s_.release_ticks = 0;
    s_.p_WE_pivot = in.body.p_W + R_WB * PivotInBody(geometry_, in.joint.d_m);
    return;
  }
  if (TurnGoesWrong(in)) return;
  // pivot the body about E, which keeps the plate where it touches the wall
  const double step_rad =
      s_.turn_direction * params_.approach_turn_rate_dps * kDegToRad * period_s_;
  s_.gamma_des_rad += step_rad;
  const Eigen::Vector3d p_WB_des =
      s_.p_WE_pivot - Rz(s_.gamma_des_rad) * PivotInBody(geometry_, 0.0);
  SetFreeSetpoint(p_WB_des, Eigen::Vector3d::Zero());
  s_.yaw_rate_ff_radps = step_rad / period_s_;
  s_.v_WB_ff_mps = s_.yaw_rate_ff_radps * Eigen::Vector3d::UnitZ().cross(p_WB_des - s_.p_WE_pivot);
  // release once the plate lies flat on a wall nearly ahead for a while (a plate swinging
  // through zero from its wrong-way stop passes faster)
  const bool small = std::abs(in.joint.theta_rad) < params_.approach_turn_release_deg * kDegToRad;
  s_.release_ticks = small ? s_.release_ticks + 1 : 0;
  if (s_.release_ticks * period_s_ >= 0.5) {
    RestartApproach(in);
    return;
  }
  if (std::abs(s_.gamma_des_rad - s_.turn_start_gamma_rad) > turn_max_rad_) {
    Abort(MissionEventType::kApproachTimeout, MissionOutcome::kApproachTimeout, in.t_us,
          Rz(s_.gamma_des_rad) * Eigen::Vector3d::UnitY());
  }
}

bool Mission::TurnGoesWrong(const MissionInputs& in) {
  const double theta_rad = in.joint.theta_rad;
  // a plate lying flat on the wall reads the wall's angle, so a turn toward the wall makes
  // |theta| shrink; the plate swinging through zero (off its wrong-way stop) starts a new
  // reference, and a plate pinned at its stop does not move at all. Small angles say nothing
  // (a plate that leaves the wall for a moment reads its rest angle, and the turn releases there)
  if (!std::isfinite(theta_rad) ||
      std::abs(theta_rad) < params_.approach_turn_release_deg * kDegToRad) {
    return false;
  }
  const double ref_rad = s_.turn_theta_ref_rad;
  if (theta_rad * ref_rad < 0.0 || std::abs(theta_rad) < std::abs(ref_rad)) {
    s_.turn_theta_ref_rad = theta_rad;
  }
  const double growth_rad = std::abs(theta_rad) - std::abs(s_.turn_theta_ref_rad);
  // a plate pinned at its stop only jitters: growth this small is not the turn's doing
  const bool toward_limit = growth_rad > kTurnGrowthNoiseRad;
  const bool too_close =
      toward_limit && FlatPlateWallClearance(outline_, geometry_, in.joint.d_m, theta_rad) <
                          params_.approach_turn_clearance_m;
  const bool wrong_way = params_.approach_turn_reverse_deg > 0.0 &&
                         growth_rad > params_.approach_turn_reverse_deg * kDegToRad;
  if (!too_close && !wrong_way) return false;
  if (!too_close && s_.turn_reversals == 0) {
    Emit(MissionEventType::kApproachTurnReversed, in.t_us);
    ++s_.turn_reversals;
    s_.turn_direction = -s_.turn_direction;
    s_.turn_theta_ref_rad = theta_rad;
    return false;
  }
  // back along the line of sight at the current heading, away from the wall the plate is on
  Abort(MissionEventType::kApproachTimeout, MissionOutcome::kApproachTimeout, in.t_us,
        Rz(s_.gamma_des_rad) * Eigen::Vector3d::UnitY());
  return true;
}

void Mission::RestartApproach(const MissionInputs& in) {
  s_.turn_phase = TurnPhase::kNone;
  s_.yaw_rate_ff_radps = 0.0;
  s_.v_WB_ff_mps.setZero();
  s_.approach_yaw_rad = s_.gamma_des_rad;
  // the new line of sight from the plate that touches the wall: approach_depth_m behind it
  const Eigen::Matrix3d R_W_des = Rz(s_.gamma_des_rad);
  const Eigen::Vector3d p_WO_touch =
      s_.p_WE_pivot + R_W_des * (TcpInBody(geometry_, 0.0, 0.0) - PivotInBody(geometry_, 0.0));
  const Eigen::Vector3d u_W = R_W_des * -Eigen::Vector3d::UnitY();
  s_.p_WB_hover = s_.p_WB_des;
  s_.p_WB_approach_target =
      BodyFromTcp(geometry_, p_WO_touch + params_.approach_depth_m * u_W, R_W_des, 0.0, 0.0);
  s_.state_entry_us = in.t_us;
  // the driver's setZero again: the turn rolled the ball
  detector_.Reset(in.trackball);
}

void Mission::TickDepart(const MissionInputs& in) {
  const double elapsed_s = ToSeconds(in.t_us - s_.state_entry_us);
  const double ramp_s = params_.depart_distance_m / params_.depart_speed_mps;
  const double s_m = std::min(params_.depart_distance_m, params_.depart_speed_mps * elapsed_s);
  SetFreeSetpoint(s_.move_start_W + s_m * s_.depart_direction_W,
                  elapsed_s < ramp_s
                      ? Eigen::Vector3d(params_.depart_speed_mps * s_.depart_direction_W)
                      : Eigen::Vector3d::Zero());
  if (elapsed_s >= ramp_s + params_.depart_hold_s) EnterLand(in.t_us);
}

void Mission::TickLand(const MissionInputs& in) {
  const double elapsed_s = ToSeconds(in.t_us - s_.state_entry_us);
  const double ground_z = s_.p_WB_start.z();
  const double height_m = std::max(0.0, s_.move_start_W.z() - ground_z);
  const double ramp_s = height_m / params_.land_speed_mps;
  const double drop_m = std::min(height_m, params_.land_speed_mps * elapsed_s);
  SetFreeSetpoint(s_.move_start_W - Eigen::Vector3d(0.0, 0.0, drop_m),
                  elapsed_s < ramp_s ? Eigen::Vector3d(0.0, 0.0, -params_.land_speed_mps)
                                     : Eigen::Vector3d::Zero());
  if (elapsed_s >= ramp_s + params_.land_settle_s) Transition(MissionState::kDone, in.t_us);
}

void Mission::EnterDepart(int64_t t_us, const Eigen::Vector3d& direction_W) {
  Transition(MissionState::kDepart, t_us);
  s_.move_start_W = s_.p_WB_des;
  s_.depart_direction_W = Horizontal(direction_W, Rz(s_.gamma_des_rad) * Eigen::Vector3d::UnitY());
  s_.v_WB_ff_mps.setZero();
  s_.yaw_rate_ff_radps = 0.0;
}

void Mission::Abort(MissionEventType event, MissionOutcome outcome, int64_t t_us,
                    const Eigen::Vector3d& direction_W) {
  Emit(event, t_us);
  if (s_.abort_reason == MissionOutcome::kInProgress) s_.abort_reason = outcome;
  EnterDepart(t_us, direction_W);
}

void Mission::EnterLand(int64_t t_us) {
  Transition(MissionState::kLand, t_us);
  s_.move_start_W = s_.p_WB_des;
}

// --- contact -----------------------------------------------------------------------------------

void Mission::EnterContact(const MissionInputs& in) {
  const Eigen::Matrix3d R_WB = BodyRotation(in.body);
  s_.t_contact_us = in.t_us;
  s_.wall = EstimateWallFrame(geometry_, in.body.p_W, R_WB, in.joint.d_m, in.joint.theta_rad);
  s_.wall_valid = true;
  Emit(MissionEventType::kContactDetected, in.t_us);
  Transition(MissionState::kContact, in.t_us);

  // gamma_des(t_c): paper = mocap yaw, unwrapped next to the approach yaw so it stays continuous
  const bool from_mocap = params_.alignment && !params_.align_initial_yaw_compat;
  s_.gamma_des_rad = from_mocap ? s_.approach_yaw_rad + WrapAngle(YawOf(R_WB) - s_.approach_yaw_rad)
                                : s_.approach_yaw_rad;
  aligner_.Reset(s_.gamma_des_rad);
  pid_.Reset();
  pid_.ObserveJoint(in.joint);
  s_.gate_open = false;
  s_.align_start_us = in.t_us;
  s_.normal_bias_m = 0.0;
  s_.trajectory_paused_us = 0;
  s_.trajectory_time_us = 0;
  s_.t_finished_us = -1;
  SetContactSetpoint(trajectory_.Sample(0.0), s_.normal_bias_m, 0.0);
}

void Mission::OpenGate(int64_t t_us) {
  s_.gate_open = true;
  if (s_.t_aligned_us < 0) s_.t_aligned_us = t_us;
  s_.delay_start_us = t_us;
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
    s_.gamma_des_rad = aligner_.gamma_des_rad();
  }
  if (!s_.gate_open &&
      (!params_.alignment || std::abs(theta_rad) < params_.align_gate_deg * kDegToRad)) {
    OpenGate(in.t_us);
  }
  if (s_.gate_open && params_.distance_control) pid_.Update();

  if (s_.gate_open && in.t_us - s_.delay_start_us >= ToMicros(params_.trajectory_delay_s)) {
    EnterFollow(in.t_us);
  } else if (!s_.gate_open && in.t_us - s_.align_start_us > ToMicros(params_.align_timeout_s)) {
    SetContactSetpoint(trajectory_.Sample(0.0), s_.normal_bias_m + PidOffset(), 0.0);
    Abort(MissionEventType::kAlignTimeout, MissionOutcome::kAlignTimeout, in.t_us,
          s_.wall.R_WS * Eigen::Vector3d::UnitY());
    return;
  }
  s_.trajectory_time_us = TrajectoryTimeUs(in.t_us);
  SetContactSetpoint(trajectory_.Sample(ToSeconds(s_.trajectory_time_us)),
                     s_.normal_bias_m + PidOffset(), increment_rad);
}

void Mission::EnterFollow(int64_t t_us) {
  Transition(MissionState::kFollow, t_us);
  s_.follow_run_start_us = t_us;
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
    s_.gamma_des_rad = aligner_.gamma_des_rad();
  }
  if (params_.distance_control) pid_.Update();
  s_.trajectory_time_us = TrajectoryTimeUs(in.t_us);
  const TrajectorySample sample = trajectory_.Sample(ToSeconds(s_.trajectory_time_us));
  SetContactSetpoint(sample, s_.normal_bias_m + PidOffset(), increment_rad);
  if (!sample.finished) return;
  if (s_.t_finished_us < 0) {
    s_.t_finished_us = in.t_us;
    Emit(MissionEventType::kTrajectoryFinished, in.t_us);
  }
  // stay pressed at the end point so the vehicle catches up before it backs off
  if (in.t_us - s_.t_finished_us >= ToMicros(params_.trajectory_end_hold_s)) {
    EnterDepart(in.t_us, s_.wall.R_WS * Eigen::Vector3d::UnitY());
  }
}

void Mission::EnterLostContact(const MissionInputs& in, MissionState from) {
  Emit(MissionEventType::kContactLost, in.t_us);
  Transition(MissionState::kLostContact, in.t_us);
  s_.resume_state = from;
  // freeze the path at the last commanded point
  s_.trajectory_paused_us = s_.trajectory_time_us;
  pid_.Reset();
  pid_.ObserveJoint(in.joint);
  TrajectorySample held = trajectory_.Sample(ToSeconds(s_.trajectory_time_us));
  held.v_SO_mps.setZero();
  // the wall was at the setpoint's offset; the re-approach starts where the TCP is now (a push
  // may have moved it far off), at least reapproach_backoff_m in front of that, so the position
  // loop never flies the vehicle back into the wall at full speed
  s_.reapproach_start_m = s_.normal_offset_m;
  s_.reapproach_settled = false;
  s_.settle_ticks = 0;
  // theta = 0 when the body yaw equals the wall frame's (R_WO = R_WB Rz(theta))
  s_.reapproach_yaw_target_rad =
      params_.reapproach_face_wall && params_.alignment
          ? s_.gamma_des_rad + WrapAngle(s_.wall.yaw_WS_rad - s_.gamma_des_rad)
          : s_.gamma_des_rad;
  s_.p_WB_previous = in.body.p_W;
  const double tcp_offset_m = TcpOffsetFromHeld(in, held);
  s_.reapproach_offset_m =
      std::isfinite(tcp_offset_m)
          ? std::max(tcp_offset_m, s_.reapproach_start_m + params_.reapproach_backoff_m)
          : s_.reapproach_start_m + params_.reapproach_backoff_m;
  SetContactSetpoint(held, s_.reapproach_offset_m, 0.0);
}

double Mission::TcpOffsetFromHeld(const MissionInputs& in, const TrajectorySample& held) const {
  const Eigen::Matrix3d R_WB = BodyRotation(in.body);
  const Eigen::Vector3d p_WO_now =
      in.body.p_W + R_WB * TcpInBody(geometry_, in.joint.d_m, in.joint.theta_rad);
  const Eigen::Vector3d p_WO_held = s_.wall.p_WO_c + s_.wall.R_WS * held.p_SO_m;
  return (s_.wall.R_WS.transpose() * (p_WO_now - p_WO_held)).y();
}

void Mission::TickLostContact(const MissionInputs& in) {
  TrajectorySample held = trajectory_.Sample(ToSeconds(s_.trajectory_time_us));
  held.v_SO_mps.setZero();
  if (detector_.Update(in.t_us, in.joint, in.trackball) == ContactEvent::kContactRegained) {
    Emit(MissionEventType::kContactRegained, in.t_us);
    // the wall is where the TCP touches it now (the setpoint ran ahead of the body while the
    // spring took up the contact): that depth is kept for the rest of the path
    const double touch_offset_m = TcpOffsetFromHeld(in, held);
    s_.normal_bias_m = std::isfinite(touch_offset_m) ? touch_offset_m : s_.reapproach_offset_m;
    aligner_.Reset(s_.gamma_des_rad);  // the yaw law goes on from the heading that faced the wall
    Transition(s_.resume_state, in.t_us);
    if (s_.resume_state == MissionState::kFollow) {
      s_.follow_run_start_us = in.t_us;
    } else {
      s_.align_start_us = in.t_us;
      s_.delay_start_us = in.t_us;
    }
    SetContactSetpoint(held, s_.normal_bias_m, 0.0);
    return;
  }
  // a push stores its force in the position loop's integrator; when it ends the vehicle shoots
  // back past its setpoint: close in only once it has settled where it is held
  if (!s_.reapproach_settled) {
    // turn toward the wall while holding, pivoting about the TCP (no contact: nothing to push)
    const double max_step_rad = params_.approach_turn_rate_dps * kDegToRad * period_s_;
    const double step_rad =
        std::clamp(s_.reapproach_yaw_target_rad - s_.gamma_des_rad, -max_step_rad, max_step_rad);
    s_.gamma_des_rad += step_rad;
    const double speed_mps = (in.body.p_W - s_.p_WB_previous).norm() / period_s_;
    const bool facing = std::abs(s_.reapproach_yaw_target_rad - s_.gamma_des_rad) < 1e-9;
    s_.settle_ticks = speed_mps < kSettledSpeedMps && facing ? s_.settle_ticks + 1 : 0;
    s_.p_WB_previous = in.body.p_W;
    s_.reapproach_settled = s_.settle_ticks * period_s_ >= kSettledHoldS;
    SetContactSetpoint(held, s_.reapproach_offset_m, step_rad);
    return;
  }
  // fast while farther than the back-off from the last contact, then at the re-approach speed
  const bool far = s_.reapproach_offset_m > s_.reapproach_start_m + params_.reapproach_backoff_m;
  const double speed_mps = far ? params_.reapproach_fast_mps : params_.reapproach_speed_mps;
  s_.reapproach_offset_m -= speed_mps * period_s_;
  if (s_.reapproach_start_m - s_.reapproach_offset_m > params_.reapproach_max_m) {
    Abort(MissionEventType::kRecoveryFailed, MissionOutcome::kRecoveryFailed, in.t_us,
          s_.wall.R_WS * Eigen::Vector3d::UnitY());
    return;
  }
  SetContactSetpoint(held, s_.reapproach_offset_m, 0.0);
  s_.v_WB_ff_mps = -speed_mps * (s_.wall.R_WS * Eigen::Vector3d::UnitY());
}

int64_t Mission::TrajectoryTimeUs(int64_t t_us) const {
  if (s_.state != MissionState::kFollow) return s_.trajectory_paused_us;
  return s_.trajectory_paused_us + (t_us - s_.follow_run_start_us);
}

double Mission::PidOffset() const { return params_.distance_control ? pid_.offset_m() : 0.0; }

void Mission::SetContactSetpoint(const TrajectorySample& sample, double normal_offset_m,
                                 double yaw_increment_rad) {
  s_.normal_offset_m = normal_offset_m;
  s_.p_SO_des = sample.p_SO_m;
  const Eigen::Vector3d p_SO_cmd = sample.p_SO_m + Eigen::Vector3d(0.0, normal_offset_m, 0.0);
  s_.p_WO_des = s_.wall.p_WO_c + s_.wall.R_WS * p_SO_cmd;
  // IK with theta_des = 0 and d = d_des: the body pivots about the TCP as gamma_des changes
  s_.p_WB_des = BodyFromTcp(geometry_, s_.p_WO_des, DesiredAttitude(), params_.d_setpoint_m, 0.0);
  s_.yaw_rate_ff_radps = yaw_increment_rad / period_s_;
  // the path's velocity is fed forward only while it runs (ALIGN holds the start point)
  const Eigen::Vector3d v_SO_ff =
      s_.state == MissionState::kFollow ? sample.v_SO_mps : Eigen::Vector3d::Zero();
  s_.v_WB_ff_mps = s_.wall.R_WS * v_SO_ff +
                   s_.yaw_rate_ff_radps * Eigen::Vector3d::UnitZ().cross(s_.p_WB_des - s_.p_WO_des);
}

void Mission::ObserveTilt(const MocapSample& body) {
  // tilt = the body attitude with its heading removed, as a rotation vector (small angles)
  const Eigen::Matrix3d R_WB = body.q_W.toRotationMatrix();
  const Eigen::AngleAxisd tilt(Rz(-YawOf(R_WB)) * R_WB);
  const Eigen::Vector3d tilt_rv = tilt.angle() * tilt.axis();
  if (!s_.tilt_initialized) {
    s_.tilt_rv = tilt_rv;
    s_.tilt_initialized = true;
    return;
  }
  const double alpha = 1.0 - std::exp(-period_s_ / std::max(params_.ik_tilt_filter_s, 1e-6));
  s_.tilt_rv += alpha * (tilt_rv - s_.tilt_rv);
}

Eigen::Matrix3d Mission::DesiredAttitude() const {
  if (!params_.ik_use_tilt || s_.tilt_rv.norm() < 1e-12) return Rz(s_.gamma_des_rad);
  return Rz(s_.gamma_des_rad) *
         Eigen::AngleAxisd(s_.tilt_rv.norm(), s_.tilt_rv.normalized()).matrix();
}

void Mission::SetFreeSetpoint(const Eigen::Vector3d& p_WB_des, const Eigen::Vector3d& v_WB_ff_mps) {
  s_.p_WB_des = p_WB_des;
  s_.v_WB_ff_mps = v_WB_ff_mps;
  s_.p_WO_des = p_WB_des + Rz(s_.gamma_des_rad) * TcpInBody(geometry_, 0.0, 0.0);
}

void Mission::FillOutput(int64_t t_us) {
  MissionOutput& out = s_.output;
  out.t_us = t_us;
  out.state = s_.state;
  out.p_WB_des = s_.p_WB_des;
  out.yaw_des_rad = WrapAngle(s_.gamma_des_rad);
  out.v_WB_ff_mps = s_.v_WB_ff_mps;
  out.yaw_rate_ff_radps = s_.yaw_rate_ff_radps;
  out.in_contact = s_.state == MissionState::kContact || s_.state == MissionState::kAlign ||
                   s_.state == MissionState::kFollow;
  out.aligned = s_.gate_open;
  out.trajectory_active = s_.state == MissionState::kFollow;
  out.odometry_valid = out.in_contact;
  out.wall_frame_valid = s_.wall_valid;
  out.t_contact_us = s_.t_contact_us;
  out.t_aligned_us = s_.t_aligned_us;
  out.R_WS = s_.wall.R_WS;
  out.p_WO_c = s_.wall.p_WO_c;
  out.yaw_WS_rad = s_.wall.yaw_WS_rad;
  out.trajectory_time_s = ToSeconds(s_.trajectory_time_us);
  out.p_SO_des = s_.p_SO_des;
  out.p_WO_des = s_.p_WO_des;
  out.pid_offset_m = PidOffset();
  out.normal_offset_m = s_.normal_offset_m;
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
