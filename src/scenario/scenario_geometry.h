#pragma once
// Plain geometry of a scenario's world setup (docs/scenarios.md), used by the semantic
// checks: the wall plane, the take-off clearance, the contact point and the path's extent on the
// wall. Assumptions: the wall plate is centred horizontally on wall.position_m and stands on the
// ground (z in [0, wall.height_m]); the UAV meets the wall where its end-effector axis at take-off
// (-y_B at vehicle.start_yaw_deg) crosses the wall plane, at mission.takeoff_altitude_m.

#include <array>

#include "scenario/scenario.h"

namespace tacsim {

/// Outward normal of the wall surface in W (x, y): Rz(wall.yaw_deg) * (0, -1), toward the UAV.
std::array<double, 2> WallNormal(const sim::WallParams& wall);

/// The wall's x axis in W (x, y): "left" for a viewer facing the wall, x_S = y_S x z_S.
std::array<double, 2> WallLeft(const sim::WallParams& wall);

/// Signed horizontal distance [m] of vehicle.start_position_m from the wall plane, positive on
/// the UAV's side.
double StartClearance_m(const Scenario& scenario);

/// Horizontal offset [m] along WallLeft from wall.position_m of the point where the UAV's
/// end-effector axis at take-off meets the wall plane (the foot of the perpendicular from the
/// start position when that axis does not point at the wall).
double ContactOffsetAlongWall_m(const Scenario& scenario);

/// Bounding box of a path in the wall plane relative to its start point [m].
struct PathExtent {
  double x_min_m = 0.0;  ///< along the wall's x axis (left)
  double x_max_m = 0.0;
  double z_min_m = 0.0;  ///< up
  double z_max_m = 0.0;
};

/// The extent of mission.trajectory: line from the start along direction_deg for length_m;
/// sine along +x for length_m within +-amplitude_m; circle starting at 12 o'clock (centre
/// radius_m below the start); rectangle of length_m x height_m to +x and up. An unknown type has
/// an empty extent.
PathExtent TrajectoryExtent(const control::TrajectoryParams& trajectory);

}  // namespace tacsim
