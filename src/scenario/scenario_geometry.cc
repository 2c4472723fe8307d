#include "scenario/scenario_geometry.h"

#include <algorithm>
#include <cmath>
#include <optional>

#include "control/trajectory.h"
#include "core/rotation.h"

namespace tacsim {

std::array<double, 2> WallNormal(const sim::WallParams& wall) {
  // Rz(yaw) * (0, -1) = (sin yaw, -cos yaw)
  const double yaw_rad = wall.yaw_deg * kDegToRad;
  return {std::sin(yaw_rad), -std::cos(yaw_rad)};
}

std::array<double, 2> WallLeft(const sim::WallParams& wall) {
  // y_S x z_S with y_S = normal, z_S = up
  const std::array<double, 2> n = WallNormal(wall);
  return {n[1], -n[0]};
}

double StartClearance_m(const Scenario& scenario) {
  const std::array<double, 2> n = WallNormal(scenario.wall);
  const auto& p = scenario.vehicle.start_position_m;
  const auto& w = scenario.wall.position_m;
  return n[0] * (p[0] - w[0]) + n[1] * (p[1] - w[1]);
}

double ContactOffsetAlongWall_m(const Scenario& scenario) {
  const std::array<double, 2> n = WallNormal(scenario.wall);
  const std::array<double, 2> left = WallLeft(scenario.wall);
  const auto& p = scenario.vehicle.start_position_m;
  const auto& w = scenario.wall.position_m;
  // end-effector axis -y_B = Rz(yaw) * (0, -1)
  const double yaw_rad = scenario.vehicle.start_yaw_deg * kDegToRad;
  const std::array<double, 2> e = {std::sin(yaw_rad), -std::cos(yaw_rad)};
  const double clearance_m = StartClearance_m(scenario);
  const double closing = -(n[0] * e[0] + n[1] * e[1]);  // > 0 when the axis points at the wall
  std::array<double, 2> hit = {p[0] - clearance_m * n[0], p[1] - clearance_m * n[1]};
  if (clearance_m > 0.0 && closing > 0.1) {
    const double t = clearance_m / closing;
    hit = {p[0] + t * e[0], p[1] + t * e[1]};
  }
  return left[0] * (hit[0] - w[0]) + left[1] * (hit[1] - w[1]);
}

PathExtent TrajectoryExtent(const control::TrajectoryParams& trajectory) {
  PathExtent extent;
  const double length_m = trajectory.length_m;
  const std::optional<control::TrajectoryType> type = control::ParseTrajectoryType(trajectory.type);
  if (type == control::TrajectoryType::kLine) {
    const double direction_rad = trajectory.direction_deg * kDegToRad;
    const double x_end = length_m * std::cos(direction_rad);
    const double z_end = length_m * std::sin(direction_rad);
    extent = {std::min(0.0, x_end), std::max(0.0, x_end), std::min(0.0, z_end),
              std::max(0.0, z_end)};
  } else if (type == control::TrajectoryType::kSine) {
    const double amplitude_m = std::abs(trajectory.amplitude_m);
    extent = {std::min(0.0, length_m), std::max(0.0, length_m), -amplitude_m, amplitude_m};
  } else if (type == control::TrajectoryType::kCircle) {
    const double radius_m = std::abs(trajectory.radius_m);
    extent = {-radius_m, radius_m, -2.0 * radius_m, 0.0};
  } else if (type == control::TrajectoryType::kRectangle) {
    extent = {std::min(0.0, length_m), std::max(0.0, length_m), std::min(0.0, trajectory.height_m),
              std::max(0.0, trajectory.height_m)};
  }
  return extent;
}

}  // namespace tacsim
