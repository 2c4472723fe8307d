#pragma once
// Wall-following mission parameters (the scenario's `mission:` section). Defaults are the paper's
// and the authors' planner values (the authors' planner); fields the authors did not have
// (take-off, contact loss, departure, landing) are ours. The fields are documented by their Visit
// strings (`tacsim keys`).

#include <string>

#include "core/param_rules.h"

namespace tacsim::control {

struct TrajectoryParams {
  std::string type = "line";
  double speed_mps = 0.1;
  double length_m = 1.0;
  double direction_deg = 0.0;
  double amplitude_m = 0.2;
  double wavelength_m = 1.0;
  double radius_m = 0.25;
  double height_m = 0.5;

  template <typename A>
  void Serialize(A* a) {
    a->Visit("type", &type, "line | sine | circle | rectangle");
    a->Visit("speed_mps", &speed_mps, "speed along the path [m/s]");
    a->Visit("length_m", &length_m, "length along the wall (line, sine) or width (rectangle) [m]");
    a->Visit("direction_deg", &direction_deg, "line direction, 0 = wall x (left), 90 = up [deg]");
    a->Visit("amplitude_m", &amplitude_m, "sine amplitude [m]");
    a->Visit("wavelength_m", &wavelength_m, "sine wavelength [m]");
    a->Visit("radius_m", &radius_m, "circle radius [m]");
    a->Visit("height_m", &height_m, "rectangle height [m]");
  }
};

struct MissionParams {
  bool alignment = true;
  bool distance_control = true;
  TrajectoryParams trajectory;
  double planner_rate_hz = 20.0;
  double takeoff_altitude_m = 1.65;
  double takeoff_speed_mps = 0.5;
  double takeoff_hover_s = 3.0;
  double approach_speed_mps = 0.25;
  double approach_final_m = 0.0;
  double approach_final_speed_mps = 0.05;
  std::string approach_heading = "nominal";
  double approach_turn_deg = 20.0;
  double approach_turn_rate_dps = 6.0;
  double approach_turn_release_deg = 8.0;
  double approach_turn_probe_s = 0.5;
  double approach_turn_push_m = 0.003;
  double approach_turn_reverse_deg = 3.0;
  double approach_turn_clearance_m = 0.03;
  double approach_turn_max_deg = 0.0;
  double approach_depth_m = 0.02;
  double approach_timeout_s = 20.0;
  double contact_d_threshold_m = 0.001;
  double contact_tb_threshold_m = 0.03;
  double contact_hold_s = 3.0;
  double trackball_k_m_per_count = 3.14159265358979323846 * 0.019 / 425.0;
  double align_band_deg = 2.0;
  double align_rate_dps = 1.0;
  double align_gate_deg = 5.0;
  double trajectory_delay_s = 1.0;
  bool align_initial_yaw_compat = false;
  bool ik_use_tilt = true;
  double ik_tilt_filter_s = 0.5;
  double align_timeout_s = 60.0;
  double trajectory_end_hold_s = 1.0;
  double d_setpoint_m = -0.003;
  double pid_kp = 7.5;
  double pid_kd = 0.1;
  double pid_ki = 0.3;
  double pid_integral_limit_m = 0.05;
  double pid_output_limit_m = 0.10;
  bool pid_reference_compat_sign = false;
  double depart_distance_m = 0.5;
  double depart_speed_mps = 0.2;
  double depart_hold_s = 1.0;
  double land_speed_mps = 0.3;
  double land_settle_s = 2.0;
  double contact_lost_s = 0.5;
  double contact_regain_hold_s = 0.25;
  double reapproach_speed_mps = 0.02;
  double reapproach_max_m = 0.15;
  double reapproach_backoff_m = 0.02;
  double reapproach_fast_mps = 0.1;
  bool reapproach_face_wall = true;
  std::string feedback = "mocap";

  template <typename A>
  void Serialize(A* a) {
    a->Visit("alignment", &alignment, "2-point yaw alignment (paper eqs 11-13)");
    a->Visit("feedback", &feedback,
             "position feedback: mocap (paper) | tactile (mocap until the first contact, then "
             "the tactile-inertial estimator)");
    a->Visit("distance_control", &distance_control, "PID on the linear compliance d");
    a->Visit("trajectory", &trajectory, "path in the wall frame S");
    a->Visit("planner_rate_hz", &planner_rate_hz, "planner rate [Hz]");
    a->Visit("takeoff_altitude_m", &takeoff_altitude_m,
             "hover altitude of body B above its take-off point [m]");
    a->Visit("takeoff_speed_mps", &takeoff_speed_mps, "climb rate of the take-off ramp [m/s]");
    a->Visit("takeoff_hover_s", &takeoff_hover_s, "hover time before the approach [s]");
    a->Visit("approach_speed_mps", &approach_speed_mps, "approach speed [m/s]");
    a->Visit("approach_depth_m", &approach_depth_m, "approach target behind the wall surface [m]");
    a->Visit("approach_final_m", &approach_final_m,
             "last part of the approach ramp flown at approach_final_speed_mps, less overshoot "
             "when the wall comes early (0 = none, the paper's approach) [m]");
    a->Visit("approach_final_speed_mps", &approach_final_speed_mps,
             "speed of the last approach_final_m of the approach [m/s]");
    a->Visit("approach_heading", &approach_heading,
             "nominal = the approach flies vehicle.start_yaw_deg (take-off heading jitter flown "
             "out in the climb) | takeoff = the heading the vehicle stood at");
    a->Visit("approach_turn_deg", &approach_turn_deg,
             "|theta| above this in the approach (a wall at a large angle): stop and turn toward "
             "the wall before pressing; 0 = off (paper) [deg]");
    a->Visit("approach_turn_rate_dps", &approach_turn_rate_dps,
             "yaw rate of the approach turn [deg/s]");
    a->Visit("approach_turn_release_deg", &approach_turn_release_deg,
             "|theta| below this ends the approach turn [deg]");
    a->Visit("approach_turn_probe_s", &approach_turn_probe_s,
             "hold before the approach turn, reading the wall's sideways push [s]");
    a->Visit("approach_turn_push_m", &approach_turn_push_m,
             "push-off along x_B that sets the turn direction (else the sign of theta) [m]");
    a->Visit("approach_turn_reverse_deg", &approach_turn_reverse_deg,
             "|theta| growing this far above its smallest value (same sign) in the approach "
             "turn: the turn goes the wrong way; reverse once, give up (approach_timeout) the "
             "second time; 0 = never [deg]");
    a->Visit("approach_turn_clearance_m", &approach_turn_clearance_m,
             "clearance the approach turn keeps between the vehicle's outline (frame, rotor "
             "disks, legs) and the wall the plate lies on: a turn that makes |theta| grow past "
             "its angle gives up (approach_timeout) [m]");
    a->Visit("approach_turn_max_deg", &approach_turn_max_deg,
             "approach turn without release beyond this: give up (approach_timeout); 0 = the "
             "rotor reach (|theta| at which the outline touches the wall at d = 0) [deg]");
    a->Visit("approach_timeout_s", &approach_timeout_s,
             "abort (back off, land) when no stable contact this long after the approach ramp "
             "ends [s]");
    a->Visit("contact_d_threshold_m", &contact_d_threshold_m, "epsilon_JS on |d| [m]");
    a->Visit("contact_tb_threshold_m", &contact_tb_threshold_m, "epsilon_TB trackball travel [m]");
    a->Visit("contact_hold_s", &contact_hold_s, "t_e: contact condition hold time [s]");
    a->Visit("trackball_k_m_per_count", &trackball_k_m_per_count,
             "trackball scale of the contact detector, k0 = pi * D / N of the X19 [m/count]");
    a->Visit("align_band_deg", &align_band_deg, "theta_band: yaw controller dead band [deg]");
    a->Visit("align_rate_dps", &align_rate_dps, "gamma_dot_des: 2-point yaw rate [deg/s]");
    a->Visit("align_gate_deg", &align_gate_deg, "|theta| below which the trajectory starts [deg]");
    a->Visit("trajectory_delay_s", &trajectory_delay_s, "delay from alignment to trajectory [s]");
    a->Visit("ik_use_tilt", &ik_use_tilt,
             "planner IK (eq 5) with the measured body roll and pitch; false = the authors' code, "
             "Rz(gamma_des) only: the TCP sinks by ~0.47 m * sin(tilt) in contact");
    a->Visit("ik_tilt_filter_s", &ik_tilt_filter_s, "low-pass time constant of that tilt [s]");
    a->Visit("align_initial_yaw_compat", &align_initial_yaw_compat,
             "start the yaw law, gamma_des(t_c), at the approach yaw setpoint (authors' code) "
             "instead of the mocap body yaw at t_c (paper)");
    a->Visit("align_timeout_s", &align_timeout_s,
             "abort (back off, land) when |theta| stays above the gate this long after "
             "contact [s]");
    a->Visit("trajectory_end_hold_s", &trajectory_end_hold_s,
             "hold the path end point in contact this long before departing [s]");
    a->Visit("d_setpoint_m", &d_setpoint_m, "distance-control setpoint of d [m]");
    a->Visit("pid_kp", &pid_kp, "distance PID P gain, the authors' flown branch (HEAD: 8.5) [m/m]");
    a->Visit("pid_kd", &pid_kd, "distance PID D gain (HEAD's 2.0 limit-cycles here) [m/(m/s)]");
    a->Visit("pid_ki", &pid_ki, "distance PID integral gain [m/(m s)]");
    a->Visit("pid_integral_limit_m", &pid_integral_limit_m, "anti-windup limit of the I term [m]");
    a->Visit("pid_output_limit_m", &pid_output_limit_m, "limit of the PID offset [m]");
    a->Visit("pid_reference_compat_sign", &pid_reference_compat_sign,
             "use the authors' code sign for P and I (destabilising; for A/B tests)");
    a->Visit("depart_distance_m", &depart_distance_m, "back-off distance after the path [m]");
    a->Visit("depart_speed_mps", &depart_speed_mps, "back-off speed along +y_S [m/s]");
    a->Visit("depart_hold_s", &depart_hold_s, "hover after the back-off, before landing [s]");
    a->Visit("land_speed_mps", &land_speed_mps, "descent rate of the landing setpoint [m/s]");
    a->Visit("land_settle_s", &land_settle_s,
             "time with the setpoint on the ground before done [s]");
    a->Visit("contact_lost_s", &contact_lost_s,
             "|d| below epsilon_JS and no trackball motion this long = contact lost [s]");
    a->Visit("contact_regain_hold_s", &contact_regain_hold_s,
             "|d| above epsilon_JS this long after a loss = contact regained [s]");
    a->Visit("reapproach_speed_mps", &reapproach_speed_mps,
             "re-approach speed along -y_S after a contact loss [m/s]");
    a->Visit("reapproach_max_m", &reapproach_max_m,
             "re-approach travel along -y_S past the last contact before giving up (back off, "
             "land) [m]");
    a->Visit("reapproach_backoff_m", &reapproach_backoff_m,
             "the re-approach starts at the TCP (never back into the wall), at least this far in "
             "front of the last contact [m]");
    a->Visit("reapproach_fast_mps", &reapproach_fast_mps,
             "re-approach speed while farther from the wall than reapproach_backoff_m [m/s]");
    a->Visit("reapproach_face_wall", &reapproach_face_wall,
             "after a contact loss, turn about the TCP (approach turn rate) to face the wall frame "
             "of the first contact before closing in (an angled re-contact pushes the yaw off)");
  }
};

/// The one rulebook of a trajectory section (keys relative to `mission.trajectory:`); the
/// scenario validation reports every broken rule, WallTrajectory refuses the first.
void CheckRules(const TrajectoryParams& params, RuleCheck* rules);
/// The same for a mission section, its trajectory under "trajectory." (keys relative to
/// `mission:`); Mission refuses the first broken rule.
void CheckRules(const MissionParams& params, RuleCheck* rules);

/// "" when valid, else "mission.trajectory.KEY: what is wrong" (the first broken rule).
std::string CheckTrajectoryParams(const TrajectoryParams& params);

/// "" when valid, else "mission.KEY: what is wrong" for the first broken rule.
std::string CheckMissionParams(const MissionParams& params);

}  // namespace tacsim::control
