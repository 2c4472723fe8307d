#include "scenario/envelope.h"

#include <cmath>
#include <cstdio>
#include <optional>

#include "control/mission_params.h"
#include "control/trajectory.h"

namespace tacsim {
namespace {

std::string Num(double value) {
  char text[32];
  std::snprintf(text, sizeof(text), "%g", value);
  return text;
}

void CheckRange(const std::string& key, double value, const Range& range, const char* note,
                std::vector<std::string>* out) {
  if (range.Contains(value)) return;
  std::string line = key + " = " + Num(value) + " is outside the operating envelope [" +
                     Num(range.min) + ", " + Num(range.max) + "]";
  if (note != nullptr && note[0] != '\0') line += std::string(" (") + note + ")";
  out->push_back(line);
}

// the path's size keys against the envelope of its type
void CheckTrajectory(const control::TrajectoryParams& t, const OperatingEnvelope& e,
                     std::vector<std::string>* out) {
  const std::string key = "mission.trajectory.";
  const std::optional<control::TrajectoryType> type = control::ParseTrajectoryType(t.type);
  if (type == control::TrajectoryType::kLine) {
    CheckRange(key + "length_m", t.length_m, e.line_length_m, "line", out);
  } else if (type == control::TrajectoryType::kSine) {
    CheckRange(key + "length_m", t.length_m, e.sine_length_m, "sine", out);
    CheckRange(key + "amplitude_m", t.amplitude_m, e.sine_amplitude_m, "sine", out);
    CheckRange(key + "wavelength_m", t.wavelength_m, e.sine_wavelength_m, "sine", out);
  } else if (type == control::TrajectoryType::kCircle) {
    CheckRange(key + "radius_m", t.radius_m, e.circle_radius_m, "circle", out);
  } else if (type == control::TrajectoryType::kRectangle) {
    CheckRange(key + "length_m", t.length_m, e.rectangle_length_m, "rectangle", out);
    CheckRange(key + "height_m", t.height_m, e.rectangle_height_m, "rectangle", out);
  }
}

}  // namespace

const OperatingEnvelope& DeclaredEnvelope() {
  static const OperatingEnvelope envelope;
  return envelope;
}

double WallYawRelativeToTakeoff_deg(const Scenario& s) {
  const double relative = s.wall.yaw_deg - (s.vehicle.start_yaw_deg - 180.0);
  return relative - 360.0 * std::floor((relative + 180.0) / 360.0);
}

std::vector<std::string> EnvelopeWarnings(const Scenario& s) {
  const OperatingEnvelope& e = DeclaredEnvelope();
  std::vector<std::string> out;
  // the drawn wall jitter adds to the nominal angle: the envelope holds for the worst draw
  const double rel = WallYawRelativeToTakeoff_deg(s);
  const double worst = std::abs(rel) + std::abs(s.randomize.wall_yaw_deg);
  if (worst > e.wall_yaw_rel_deg.max) {
    out.push_back(
        "wall.yaw_deg = " + Num(s.wall.yaw_deg) + " is " + Num(rel) +
        " deg from the take-off heading (vehicle.start_yaw_deg " + Num(s.vehicle.start_yaw_deg) +
        ", randomize.wall_yaw_deg +-" + Num(s.randomize.wall_yaw_deg) +
        "), outside the operating envelope [" + Num(e.wall_yaw_rel_deg.min) + ", " +
        Num(e.wall_yaw_rel_deg.max) +
        "] deg (beyond ~33 deg a rotor disk reaches the wall before the balls hold it off)");
  }
  CheckRange("randomize.initial_yaw_deg", s.randomize.initial_yaw_deg, e.initial_yaw_jitter_deg, "",
             &out);
  CheckRange("mission.trajectory.speed_mps", s.mission.trajectory.speed_mps, e.speed_mps, "", &out);
  CheckRange("wall.friction", s.wall.friction, e.friction,
             s.wall.friction < e.friction.min ? "below it the balls slide: the slip regime" : "",
             &out);
  CheckRange("end_effector.spring_stiffness_npm", s.end_effector.spring_stiffness_npm, e.spring_npm,
             "", &out);
  const double force_n = s.end_effector.spring_stiffness_npm * std::abs(s.mission.d_setpoint_m);
  if (force_n > e.max_setpoint_force_n + 1e-9) {
    out.push_back(
        "mission.d_setpoint_m = " + Num(s.mission.d_setpoint_m) + " presses " + Num(force_n) +
        " N with end_effector.spring_stiffness_npm = " + Num(s.end_effector.spring_stiffness_npm) +
        ", outside the operating envelope (at most " + Num(e.max_setpoint_force_n) +
        " N: more leaves the vehicle no yaw authority while it pushes)");
  }
  CheckTrajectory(s.mission.trajectory, e, &out);
  return out;
}

double EstimateAlignment_s(const Scenario& s) {
  const control::MissionParams& m = s.mission;
  if (!m.alignment || !(m.align_rate_dps > 0.0)) return 0.0;
  // a nominal approach heading flies the take-off jitter out before the wall
  const double heading_jitter_deg =
      ValueOf(control::kApproachHeadings, m.approach_heading) == control::ApproachHeading::kTakeoff
          ? std::abs(s.randomize.initial_yaw_deg)
          : 0.0;
  const double misalignment_deg = std::abs(WallYawRelativeToTakeoff_deg(s)) +
                                  std::abs(s.randomize.wall_yaw_deg) + heading_jitter_deg;
  return std::max(0.0, misalignment_deg - m.align_gate_deg) / m.align_rate_dps;
}

double EstimatePath_s(const Scenario& s) {
  try {
    return control::WallTrajectory(s.mission.trajectory).duration_s();
  } catch (const std::exception&) {
    return 0.0;
  }
}

double EstimateMissionDuration_s(const Scenario& s) {
  const control::MissionParams& m = s.mission;
  const double takeoff_s = m.takeoff_altitude_m / m.takeoff_speed_mps + m.takeoff_hover_s;
  // the approach runs from the hover point to the wall's foot of the perpendicular at most
  const double start_x = s.vehicle.start_position_m[0] - s.wall.position_m[0];
  const double start_y = s.vehicle.start_position_m[1] - s.wall.position_m[1];
  const double yaw = s.wall.yaw_deg * 3.14159265358979323846 / 180.0;
  const double clearance_m = std::abs(-std::sin(yaw) * start_x + std::cos(yaw) * start_y);
  const double approach_s = clearance_m / m.approach_speed_mps + m.contact_hold_s;
  const double align_s = EstimateAlignment_s(s);
  const double follow_s = m.trajectory_delay_s + EstimatePath_s(s) + m.trajectory_end_hold_s;
  const double depart_s = m.depart_distance_m / m.depart_speed_mps + m.depart_hold_s;
  const double land_s = (m.takeoff_altitude_m + 0.5) / m.land_speed_mps + m.land_settle_s;
  return takeoff_s + approach_s + align_s + follow_s + depart_s + land_s;
}

std::string DurationWarning(const Scenario& s) {
  const double needed_s = EstimateMissionDuration_s(s);
  if (s.duration_s >= needed_s) return "";
  return "duration_s = " + Num(s.duration_s) + " is shorter than the mission's estimated " +
         Num(std::ceil(needed_s)) +
         " s (take-off, approach, alignment, path, departure, landing): the run will likely end "
         "with mission_outcome duration_elapsed";
}

}  // namespace tacsim
