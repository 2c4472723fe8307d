#include "control/mission_rules.h"

#include "control/mission_params.h"
#include "control/trajectory.h"
#include "core/number_text.h"

namespace tacsim::control {

void CheckRules(const TrajectoryParams& p, RuleCheck* r) {
  const auto type = ParseTrajectoryType(p.type);
  r->OneOf("type", p.type, kTrajectoryTypes);
  if (!type) return;  // what else is required depends on the type
  r->Positive("speed_mps", p.speed_mps);
  switch (*type) {
    case TrajectoryType::kLine:
      r->Positive("length_m", p.length_m);
      r->Finite("direction_deg", p.direction_deg);
      break;
    case TrajectoryType::kSine:
      r->Positive("length_m", p.length_m);
      r->NonNegative("amplitude_m", p.amplitude_m);
      r->Positive("wavelength_m", p.wavelength_m);
      break;
    case TrajectoryType::kCircle:
      r->Positive("radius_m", p.radius_m);
      break;
    case TrajectoryType::kRectangle:
      r->Positive("length_m", p.length_m);
      r->Positive("height_m", p.height_m);
      break;
  }
}

void CheckRules(const MissionParams& p, RuleCheck* r, double stroke_m) {
  r->Nested("trajectory.", p.trajectory);
  r->OneOf("feedback", p.feedback, kFeedbackModes);
  r->OneOf("approach_heading", p.approach_heading, kApproachHeadings);
  r->Positive("planner_rate_hz", p.planner_rate_hz);
  r->Positive("takeoff_altitude_m", p.takeoff_altitude_m);
  r->Positive("takeoff_speed_mps", p.takeoff_speed_mps);
  r->NonNegative("takeoff_hover_s", p.takeoff_hover_s);
  r->Positive("approach_speed_mps", p.approach_speed_mps);
  r->NonNegative("approach_depth_m", p.approach_depth_m);
  r->NonNegative("approach_final_m", p.approach_final_m);
  r->Positive("approach_final_speed_mps", p.approach_final_speed_mps);
  r->NonNegative("approach_turn_deg", p.approach_turn_deg);
  r->Positive("approach_turn_rate_dps", p.approach_turn_rate_dps);
  r->NonNegative("approach_turn_release_deg", p.approach_turn_release_deg);
  r->NonNegative("approach_turn_probe_s", p.approach_turn_probe_s);
  r->NonNegative("approach_turn_push_m", p.approach_turn_push_m);
  r->NonNegative("approach_turn_reverse_deg", p.approach_turn_reverse_deg);
  r->NonNegative("approach_turn_clearance_m", p.approach_turn_clearance_m);
  r->NonNegative("approach_turn_max_deg", p.approach_turn_max_deg);
  r->NonNegative("approach_timeout_s", p.approach_timeout_s);
  r->NonNegative("contact_d_threshold_m", p.contact_d_threshold_m);
  r->NonNegative("contact_tb_threshold_m", p.contact_tb_threshold_m);
  r->NonNegative("contact_hold_s", p.contact_hold_s);
  r->Positive("trackball_k_m_per_count", p.trackball_k_m_per_count);
  r->NonNegative("align_band_deg", p.align_band_deg);
  r->NonNegative("align_rate_dps", p.align_rate_dps);
  r->Positive("align_gate_deg", p.align_gate_deg);
  r->NonNegative("trajectory_delay_s", p.trajectory_delay_s);
  r->NonNegative("align_timeout_s", p.align_timeout_s);
  r->NonNegative("trajectory_end_hold_s", p.trajectory_end_hold_s);
  r->Finite("d_setpoint_m", p.d_setpoint_m);
  if (stroke_m > 0.0) {
    r->Require(!(p.d_setpoint_m > 0.0 || p.d_setpoint_m < -stroke_m), "d_setpoint_m",
               "must be in [-end_effector.stroke_m, 0] = [" + FormatNumber(-stroke_m) +
                   ", 0] (d <= 0 in compression), got " + FormatNumber(p.d_setpoint_m));
  } else {
    r->Require(!(p.d_setpoint_m > 0.0), "d_setpoint_m",
               "must be <= 0 (d is negative in compression), got " + FormatNumber(p.d_setpoint_m));
  }
  r->NonNegative("pid_kp", p.pid_kp);
  r->NonNegative("pid_kd", p.pid_kd);
  r->NonNegative("pid_ki", p.pid_ki);
  r->NonNegative("pid_integral_limit_m", p.pid_integral_limit_m);
  r->NonNegative("pid_output_limit_m", p.pid_output_limit_m);
  r->NonNegative("depart_distance_m", p.depart_distance_m);
  r->Positive("depart_speed_mps", p.depart_speed_mps);
  r->NonNegative("depart_hold_s", p.depart_hold_s);
  r->Positive("land_speed_mps", p.land_speed_mps);
  r->NonNegative("land_settle_s", p.land_settle_s);
  r->Positive("contact_lost_s", p.contact_lost_s);
  r->NonNegative("contact_regain_hold_s", p.contact_regain_hold_s);
  r->Positive("reapproach_speed_mps", p.reapproach_speed_mps);
  r->NonNegative("reapproach_max_m", p.reapproach_max_m);
  r->NonNegative("reapproach_backoff_m", p.reapproach_backoff_m);
  r->Positive("reapproach_fast_mps", p.reapproach_fast_mps);
}

std::string CheckTrajectoryParams(const TrajectoryParams& params) {
  RuleCheck rules("mission.trajectory.");
  CheckRules(params, &rules);
  return rules.FirstMessage();
}

std::string CheckMissionParams(const MissionParams& params) {
  RuleCheck rules("mission.");
  CheckRules(params, &rules);
  return rules.FirstMessage();
}

}  // namespace tacsim::control
