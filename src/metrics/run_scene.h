#pragma once
// The 3-D scene of a run for Foxglove (foxglove.SceneUpdate): the vehicle's collision outline
// (frame box, rotor disks, legs) and the arm in frame `body`, the end-effector plate and the two
// trackballs in frame `plate`, the wall plate in frame `wall`, as frame-locked primitives that
// follow the frames' transforms (run_mcap.h).

#include <nlohmann/json.hpp>

#include "core/kinematics.h"
#include "core/vehicle_outline.h"

namespace tacsim::metrics {

/// What the scene draws, from the scenario the run was flown with.
struct RunSceneGeometry {
  VehicleOutline outline;
  EeGeometry ee;                               ///< p_BE0 (the pivot at d = 0), p_EO (the X19 tip)
  double ball_radius_m[2] = {0.0095, 0.0065};  ///< X19, X13
  double wall_width_m = 6.0, wall_height_m = 4.0;
};

/// The SceneUpdate message (entities vehicle, end_effector, wall) stamped at `t_ns`.
nlohmann::json SceneUpdateJson(const RunSceneGeometry& geometry, std::int64_t t_ns);

}  // namespace tacsim::metrics
