#pragma once
// Decor geoms added to an mjvScene after mjv_updateScene: paths as chains of capsules and the
// contact-force arrow. Within scn->maxgeom always; no GL.

#include <mujoco/mujoco.h>

#include <Eigen/Core>
#include <vector>

#include "render/run_overlay.h"

namespace tacsim::render {

/// Adds `path` as capsules of `radius_m` between consecutive points, shifted by `offset_W`,
/// thinned evenly to at most `max_geoms` capsules and never past scn->maxgeom. Returns the number
/// of geoms added.
int AddPathGeoms(mjvScene* scn, const std::vector<PathPoint>& path, const Eigen::Vector3d& offset_W,
                 double radius_m, const float rgba[4], int max_geoms);

/// Adds an arrow from `from_W` to `to_W`; false when the scene is full or the arrow is empty.
bool AddArrowGeom(mjvScene* scn, const Eigen::Vector3d& from_W, const Eigen::Vector3d& to_W,
                  double width_m, const float rgba[4]);

/// All overlays of `overlay`: the true path (green), the estimated path (magenta), the force
/// arrow (yellow, 0.05 m/N); the paths are lifted a few mm off the wall surface.
void AddOverlayGeoms(mjvScene* scn, const RunOverlay& overlay);

}  // namespace tacsim::render
