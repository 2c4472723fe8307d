#pragma once
// The wall-following mission planner (paper section IV, the authors' planner with the
// resolutions of section 10): a state machine run at planner_rate_hz that turns mocap, joint and
// trackball samples into body position and yaw setpoints.
//
//   TAKEOFF -> APPROACH -> CONTACT -> ALIGN -> FOLLOW -> DEPART -> LAND -> DONE
//                                       \        /
//                                     LOST_CONTACT (re-approach along -y_S, then resume)
//
// - APPROACH drives the TCP setpoint in a straight line toward MissionSetup's target behind the
//   expected wall; the position loop then presses the EE on the wall. The wall pose is unknown.
// - CONTACT (one tick, first stable contact, control/contact_detector.h): latches t_c, the mocap
//   body pose and the wall frame estimate (eqs 8-10, control/mission_wall_frame.h).
// - ALIGN: gamma_des from the two-point law (eqs 11-13, control/yaw_aligner.h); the body pivots
//   about the contact point, p_WB_des = p_WO_des - Rz(gamma_des) TcpInBody(d_des, 0). Once
//   |theta| < align_gate_deg the distance PID starts, and after trajectory_delay_s the path.
// - FOLLOW: p_WO_des = p_WO(t_c) + R_WS (p_SO_des(t) + (0, offset, 0)) (eq 14), offset = distance
//   PID (control/distance_pid.h) plus the re-approach bias; the yaw law keeps running. At the path
//   end the setpoint holds the end point (still FOLLOW) for trajectory_end_hold_s.
// - LOST_CONTACT (from ALIGN or FOLLOW): the path clock and the yaw law pause, the PID resets,
//   the setpoint moves along -y_S at reapproach_speed_mps. Contact is regained on |d| > epsilon_JS
//   held for contact_regain_hold_s (not the 3 s first-contact hold: the wall frame is known and
//   kept; waiting 3 s pressed against the wall gains nothing). The offset reached becomes a bias
//   kept for the rest of the path, and the state it came from resumes where it stopped.
// - Aborts: no stable contact approach_timeout_s after the approach ramp ends, |theta| above the
//   gate for align_timeout_s, or reapproach_max_m of re-approach go to DEPART, then LAND.
// - mission.alignment = false: the yaw stays at the approach yaw throughout and the gate opens at
//   contact. mission.distance_control = false: no PID offset.

#include <Eigen/Core>

#include "control/contact_detector.h"
#include "control/distance_pid.h"
#include "control/mission_params.h"
#include "control/mission_types.h"
#include "control/mission_wall_frame.h"
#include "control/trajectory.h"
#include "control/yaw_aligner.h"
#include "core/kinematics.h"
#include "core/vehicle_outline.h"

namespace tacsim::control {

class Mission {
 public:
  /// Throws std::invalid_argument with CheckMissionParams' message when params are invalid.
  /// `outline` is the body's collision outline: the approach turn keeps its clearance from the
  /// wall (approach_turn_clearance_m).
  Mission(const MissionParams& params, const EeGeometry& geometry,
          const VehicleOutline& outline = VehicleOutline{});

  /// Arms a new mission. The take-off point (and the landing height) is initial.body; all state,
  /// timers and estimates are cleared. The first Step emits IDLE -> TAKEOFF.
  void Reset(const MissionSetup& setup, const MissionInputs& initial);

  /// One planner tick. Call at planner_rate_hz with strictly increasing t_us (the laws use the
  /// nominal period 1 / planner_rate_hz). Allocates nothing. Throws std::logic_error before
  /// Reset and std::invalid_argument when t_us does not increase.
  MissionOutput Step(const MissionInputs& inputs);

  const MissionOutput& last_output() const { return s_.output; }
  MissionState state() const { return s_.state; }
  bool done() const { return s_.state == MissionState::kDone; }
  /// kCompleted once landed after the whole path; an abort's reason from the moment it happens
  /// (the vehicle still departs and lands); kInProgress otherwise.
  MissionOutcome outcome() const;
  /// True when the last Step detected the first stable contact (t_c = last_output().t_us): the
  /// moment to start the odometry (paper section III: the odometry integrates from t_c).
  bool ContactStartedThisTick() const;

  const MissionParams& params() const { return params_; }
  const WallTrajectory& trajectory() const { return trajectory_; }

 private:
  void Transition(MissionState to, int64_t t_us);
  void Emit(MissionEventType type, int64_t t_us);

  void TickTakeoff(const MissionInputs& in);
  void TickApproach(const MissionInputs& in);
  /// The approach turn (approach_turn_deg): probe the wall's sideways push, then pivot about E.
  void StartApproachTurn(const MissionInputs& in);
  void TickApproachTurn(const MissionInputs& in);
  /// Watches what the turn does to theta: reverses a turn that makes |theta| grow, gives up
  /// before the outline's clearance runs out. True when the turn ended (aborted).
  bool TurnGoesWrong(const MissionInputs& in);
  /// Continues the approach from the current setpoint along the line of sight at gamma_des.
  void RestartApproach(const MissionInputs& in);
  void TickAlign(const MissionInputs& in);
  void TickFollow(const MissionInputs& in);
  void TickLostContact(const MissionInputs& in);
  /// the TCP's measured offset along +y_S from the held path point (forward kinematics)
  double TcpOffsetFromHeld(const MissionInputs& in, const TrajectorySample& held) const;
  void TickDepart(const MissionInputs& in);
  void TickLand(const MissionInputs& in);

  void EnterContact(const MissionInputs& in);
  void EnterFollow(int64_t t_us);
  void EnterLostContact(const MissionInputs& in, MissionState from);
  void EnterDepart(int64_t t_us, const Eigen::Vector3d& direction_W);
  /// Emits the abort's event, latches its outcome and departs along direction_W.
  void Abort(MissionEventType event, MissionOutcome outcome, int64_t t_us,
             const Eigen::Vector3d& direction_W);
  void EnterLand(int64_t t_us);
  void OpenGate(int64_t t_us);

  /// Trajectory time at t_us [us] (paused outside FOLLOW).
  int64_t TrajectoryTimeUs(int64_t t_us) const;
  /// Body setpoint by IK from the path point, an offset along +y_S and gamma_des.
  void SetContactSetpoint(const TrajectorySample& sample, double normal_offset_m,
                          double yaw_increment_rad);
  /// Free-flight setpoint: body position, with the matching TCP point for the output.
  void SetFreeSetpoint(const Eigen::Vector3d& p_WB_des, const Eigen::Vector3d& v_WB_ff_mps);
  double PidOffset() const;
  /// Low-passes the body's tilt (roll, pitch) from mocap for the contact IK.
  void ObserveTilt(const MocapSample& body);
  /// Body attitude the contact IK assumes: Rz(gamma_des) times the filtered tilt (ik_use_tilt).
  Eigen::Matrix3d DesiredAttitude() const;
  void FillOutput(int64_t t_us);

  // configuration (and the laws' objects, whose state their own Reset clears)
  MissionParams params_;
  EeGeometry geometry_;
  VehicleOutline outline_;
  double turn_max_rad_ = 0.0;  ///< approach_turn_max_deg, or the outline's rotor reach
  double period_s_ = 0.05;
  WallTrajectory trajectory_;
  ContactDetector detector_;
  YawAligner aligner_;
  DistancePid pid_;

  enum class TurnPhase { kNone, kProbe, kTurn };

  /// Everything a mission changes while it runs. Reset assigns State{} and then the values that
  /// depend on the setup, so a second mission starts with nothing left of the first.
  struct State {
    // set by Reset
    bool armed = false;
    bool stepped = false;
    int64_t last_t_us = 0;
    Eigen::Vector3d p_WB_start = Eigen::Vector3d::Zero();
    Eigen::Vector3d p_WB_hover = Eigen::Vector3d::Zero();
    Eigen::Vector3d p_WB_approach_target = Eigen::Vector3d::Zero();
    double approach_yaw_rad = 0.0;

    // the approach turn
    TurnPhase turn_phase = TurnPhase::kNone;
    int64_t turn_phase_start_us = 0;
    Eigen::Vector3d p_WE_pivot = Eigen::Vector3d::Zero();  ///< E held during the turn
    Eigen::Vector3d p_WB_line = Eigen::Vector3d::Zero();   ///< a point of the approach line
    double turn_direction = 0.0;                           ///< +1 CCW, -1 CW
    double turn_start_gamma_rad = 0.0;
    double turn_theta_ref_rad = 0.0;  ///< theta of smallest |theta| since the turn (re)started
    int turn_reversals = 0;
    double lateral_push_sum_m = 0.0;  ///< sum of the sideways deflection over the probe
    int lateral_push_samples = 0;
    int release_ticks = 0;
    int trigger_ticks = 0;  ///< consecutive ticks with |theta| above approach_turn_deg

    // re-approach: hold until the vehicle has settled (a push's integrator kick is over)
    bool reapproach_settled = false;
    int settle_ticks = 0;
    double reapproach_yaw_target_rad = 0.0;  ///< yaw facing the latched wall frame, unwrapped
    Eigen::Vector3d p_WB_previous = Eigen::Vector3d::Zero();

    // filtered body tilt for the contact IK
    Eigen::Vector3d tilt_rv = Eigen::Vector3d::Zero();
    bool tilt_initialized = false;

    // state machine
    MissionState state = MissionState::kIdle;
    MissionOutcome abort_reason = MissionOutcome::kInProgress;  ///< latched by the first abort
    MissionState resume_state = MissionState::kAlign;
    int64_t state_entry_us = 0;

    // setpoint
    Eigen::Vector3d p_WB_des = Eigen::Vector3d::Zero();
    Eigen::Vector3d v_WB_ff_mps = Eigen::Vector3d::Zero();
    double gamma_des_rad = 0.0;  ///< continuous (unwrapped) body yaw setpoint
    double yaw_rate_ff_radps = 0.0;
    Eigen::Vector3d p_WO_des = Eigen::Vector3d::Zero();
    Eigen::Vector3d p_SO_des = Eigen::Vector3d::Zero();
    double normal_offset_m = 0.0;

    // contact phase
    WallFrameEstimate wall;
    bool wall_valid = false;
    int64_t t_contact_us = -1;
    int64_t t_aligned_us = -1;
    bool gate_open = false;
    int64_t delay_start_us = 0;        ///< trajectory_delay_s counts from here (gate or regain)
    int64_t align_start_us = 0;        ///< align_timeout_s counts from here
    int64_t trajectory_paused_us = 0;  ///< path time accumulated before the current FOLLOW run
    int64_t follow_run_start_us = 0;   ///< start of the current FOLLOW run
    int64_t trajectory_time_us = 0;    ///< path time of the last commanded point
    int64_t t_finished_us = -1;        ///< first tick at the path end, -1 before
    double normal_bias_m = 0.0;        ///< offset along +y_S kept from re-approaches
    double reapproach_offset_m = 0.0;
    double reapproach_start_m = 0.0;

    // departure and landing
    Eigen::Vector3d move_start_W = Eigen::Vector3d::Zero();
    Eigen::Vector3d depart_direction_W = Eigen::Vector3d::UnitY();

    MissionOutput output;
  };
  State s_;
};

/// A MissionSetup for an expected (nominal) wall: the TCP target lies approach_depth_m behind the
/// expected surface on the EE's line of sight (-y_B at approach_yaw_rad) from the hover point
/// takeoff_altitude_m above p_WB_start, so the approach is level and straight ahead. The expected
/// wall follows the scenario convention: its surface passes through p_W_wall_point_m (x, y) and
/// expected_wall_yaw_rad = 0 faces -y_W (a wall ahead of a UAV at yaw 180 deg), CCW positive. When
/// the line of sight does not hit the wall within 84 deg of its normal, the target lies along the
/// wall normal instead.
MissionSetup MakeApproachSetup(const MissionParams& params, const EeGeometry& geometry,
                               const Eigen::Vector3d& p_WB_start, double approach_yaw_rad,
                               const Eigen::Vector2d& p_W_wall_point_m,
                               double expected_wall_yaw_rad);

}  // namespace tacsim::control
