#pragma once
// The crash check "the frame, a rotor disk or a leg touches the wall", computed from geometry
// instead of MuJoCo contacts: the vehicle's collision geoms collide with the floor only, which
// spares the narrow phase of nine geoms against the wall box every step (the flight model's step
// costs 1.0x the reference of `tacsim bench` instead of 1.2x), while a touch still ends the run.

#include <mujoco/mujoco.h>

#include "sim/mujoco_world.h"

namespace tacsim::sim {

/// How far the vehicle's deepest collision-geom point reaches into the wall box, along the
/// wall's outward normal [m]: > 0 when it penetrates, the clearance as a negative number
/// otherwise. Each geom's deepest point toward the wall (its support point along the inward
/// normal) is tested against the box, so a geom reaching around the wall's edge from the side is
/// not seen. The balls are the end-effector's and not counted.
double VehicleWallPenetration(const mjModel* m, const mjData* d, const ModelIds& ids);

/// Radius about the body frame's origin of the sphere that holds every collision geom of the
/// vehicle body (each geom's bounding sphere), from the model alone.
double VehicleGeomRadius(const mjModel* m, const ModelIds& ids);

/// VehicleWallPenetration(...) > 0, with an early out when the sphere that holds the vehicle's
/// collision geoms (ids.vehicle_geom_radius_m about the body origin) is clear of the wall's face
/// plane: the same answer for less work on most ticks of a flight.
bool VehicleTouchesWall(const mjModel* m, const mjData* d, const ModelIds& ids);

}  // namespace tacsim::sim
