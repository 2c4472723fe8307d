#include "control/mission_params.h"

#include <cmath>
#include <sstream>

#include "control/trajectory.h"

namespace tacsim::control {
namespace {

// first failing rule wins; messages name the scenario key path
class Checker {
 public:
  explicit Checker(const char* prefix) : prefix_(prefix) {}

  void Positive(const char* key, double value) {
    if (!(value > 0.0) || !std::isfinite(value)) Fail(key, value, "must be > 0");
  }
  void NonNegative(const char* key, double value) {
    if (!(value >= 0.0) || !std::isfinite(value)) Fail(key, value, "must be >= 0");
  }
  void Finite(const char* key, double value) {
    if (!std::isfinite(value)) Fail(key, value, "must be finite");
  }
  void Custom(const char* key, bool ok, const std::string& what) {
    if (!ok && error_.empty()) error_ = prefix_ + key + ": " + what;
  }
  const std::string& error() const { return error_; }

 private:
  void Fail(const char* key, double value, const char* rule) {
    if (!error_.empty()) return;
    std::ostringstream out;
    out << prefix_ << key << ": " << rule << " (got " << value << ")";
    error_ = out.str();
  }

  std::string prefix_;
  std::string error_;
};

}  // namespace

std::string CheckTrajectoryParams(const TrajectoryParams& p) {
  Checker c("mission.trajectory.");
  const auto type = ParseTrajectoryType(p.type);
  c.Custom("type", type.has_value(),
           "unknown trajectory '" + p.type + "' (line | sine | circle | rectangle)");
  if (!type) return c.error();
  c.Positive("speed_mps", p.speed_mps);
  switch (*type) {
    case TrajectoryType::kLine:
      c.Positive("length_m", p.length_m);
      c.Finite("direction_deg", p.direction_deg);
      break;
    case TrajectoryType::kSine:
      c.Positive("length_m", p.length_m);
      c.NonNegative("amplitude_m", p.amplitude_m);
      c.Positive("wavelength_m", p.wavelength_m);
      break;
    case TrajectoryType::kCircle:
      c.Positive("radius_m", p.radius_m);
      break;
    case TrajectoryType::kRectangle:
      c.Positive("length_m", p.length_m);
      c.Positive("height_m", p.height_m);
      break;
  }
  return c.error();
}

std::string CheckMissionParams(const MissionParams& p) {
  const std::string trajectory_error = CheckTrajectoryParams(p.trajectory);
  if (!trajectory_error.empty()) return trajectory_error;
  Checker c("mission.");
  c.Positive("planner_rate_hz", p.planner_rate_hz);
  c.Positive("takeoff_altitude_m", p.takeoff_altitude_m);
  c.Positive("takeoff_speed_mps", p.takeoff_speed_mps);
  c.NonNegative("takeoff_hover_s", p.takeoff_hover_s);
  c.Positive("approach_speed_mps", p.approach_speed_mps);
  c.NonNegative("approach_depth_m", p.approach_depth_m);
  c.Custom("approach_heading", p.approach_heading == "nominal" || p.approach_heading == "takeoff",
           "must be nominal or takeoff, got '" + p.approach_heading + "'");
  c.NonNegative("approach_final_m", p.approach_final_m);
  c.Positive("approach_final_speed_mps", p.approach_final_speed_mps);
  c.NonNegative("approach_turn_deg", p.approach_turn_deg);
  c.Positive("approach_turn_rate_dps", p.approach_turn_rate_dps);
  c.NonNegative("approach_turn_release_deg", p.approach_turn_release_deg);
  c.NonNegative("approach_turn_probe_s", p.approach_turn_probe_s);
  c.NonNegative("approach_turn_push_m", p.approach_turn_push_m);
  c.NonNegative("approach_turn_reverse_deg", p.approach_turn_reverse_deg);
  c.NonNegative("approach_turn_clearance_m", p.approach_turn_clearance_m);
  c.NonNegative("approach_turn_max_deg", p.approach_turn_max_deg);
  c.NonNegative("approach_timeout_s", p.approach_timeout_s);
  c.NonNegative("contact_d_threshold_m", p.contact_d_threshold_m);
  c.NonNegative("contact_tb_threshold_m", p.contact_tb_threshold_m);
  c.NonNegative("contact_hold_s", p.contact_hold_s);
  c.Positive("trackball_k_m_per_count", p.trackball_k_m_per_count);
  c.NonNegative("align_band_deg", p.align_band_deg);
  c.NonNegative("align_rate_dps", p.align_rate_dps);
  c.Positive("align_gate_deg", p.align_gate_deg);
  c.NonNegative("trajectory_delay_s", p.trajectory_delay_s);
  c.NonNegative("align_timeout_s", p.align_timeout_s);
  c.NonNegative("trajectory_end_hold_s", p.trajectory_end_hold_s);
  c.Finite("d_setpoint_m", p.d_setpoint_m);
  c.Custom("d_setpoint_m", p.d_setpoint_m <= 0.0, "must be <= 0 (d is negative in compression)");
  c.NonNegative("pid_kp", p.pid_kp);
  c.NonNegative("pid_kd", p.pid_kd);
  c.NonNegative("pid_ki", p.pid_ki);
  c.NonNegative("pid_integral_limit_m", p.pid_integral_limit_m);
  c.NonNegative("pid_output_limit_m", p.pid_output_limit_m);
  c.NonNegative("depart_distance_m", p.depart_distance_m);
  c.Positive("depart_speed_mps", p.depart_speed_mps);
  c.NonNegative("depart_hold_s", p.depart_hold_s);
  c.Positive("land_speed_mps", p.land_speed_mps);
  c.NonNegative("land_settle_s", p.land_settle_s);
  c.Positive("contact_lost_s", p.contact_lost_s);
  c.NonNegative("contact_regain_hold_s", p.contact_regain_hold_s);
  c.Positive("reapproach_speed_mps", p.reapproach_speed_mps);
  c.NonNegative("reapproach_max_m", p.reapproach_max_m);
  c.NonNegative("reapproach_backoff_m", p.reapproach_backoff_m);
  c.Positive("reapproach_fast_mps", p.reapproach_fast_mps);
  return c.error();
}

}  // namespace tacsim::control
