#pragma once
// Camera framings of a run (side, top, follow, free), as MuJoCo free-camera parameters, and the
// rule that no camera ever sits behind the wall. Eigen only: no GL, no
// MuJoCo, so the framing is unit-tested without a context.

#include <Eigen/Core>

#include "render/render_options.h"

namespace tacsim::render {

/// The wall surface: a point on it and its S-oriented frame (columns x_S = left seen from the UAV,
/// y_S = outward normal toward the UAV, z_S = up).
struct WallPlane {
  Eigen::Vector3d p_W = Eigen::Vector3d::Zero();
  Eigen::Matrix3d R_WS = Eigen::Matrix3d::Identity();

  Eigen::Vector3d left() const { return R_WS.col(0); }
  Eigen::Vector3d normal() const { return R_WS.col(1); }
  /// Signed distance of `p` from the surface, positive on the UAV's side [m].
  double SignedDistance(const Eigen::Vector3d& p) const { return normal().dot(p - p_W); }
};

/// A MuJoCo free camera: position = lookat - distance * (cos el cos az, cos el sin az, sin el).
struct CameraPose {
  Eigen::Vector3d lookat = Eigen::Vector3d::Zero();
  double distance_m = 3.0;
  double azimuth_deg = 90.0;
  double elevation_deg = -20.0;
};

/// Where the camera is.
Eigen::Vector3d CameraPosition(const CameraPose& pose);

/// The pose that looks from `p_camera` at `p_target`; keeps `azimuth_hint_deg` when the view is
/// vertical (azimuth undefined).
CameraPose LookAt(const Eigen::Vector3d& p_camera, const Eigen::Vector3d& p_target,
                  double azimuth_hint_deg = 90.0);

/// The pose moved so that the camera is at least `margin_m` in front of the wall surface and
/// above the floor (z >= floor_margin_m); the lookat point is kept when it is itself in front of
/// the wall, otherwise it is pulled out to the margin as well.
CameraPose KeepInFrontOfWall(const CameraPose& pose, const WallPlane& wall, double margin_m = 0.3,
                             double floor_margin_m = 0.05);

/// The framings of one run. Time-smoothed framings use simulated time only, so a video is the
/// same on every machine.
class CameraRig {
 public:
  /// `p_WB_start`: the body at take-off (the top view frames it together with the wall).
  CameraRig(const WallPlane& wall, const Eigen::Vector3d& p_WB_start);

  /// The camera for `mode` given the body position at simulated time `t_s`. kFree returns the
  /// pose set by SetFree (clamped in front of the wall).
  CameraPose Update(CameraMode mode, const Eigen::Vector3d& p_WB, double t_s);

  /// The free camera (viewer mouse orbit).
  void SetFree(const CameraPose& pose) { free_ = pose; }
  const CameraPose& free() const { return free_; }
  const WallPlane& wall() const { return wall_; }

 private:
  CameraPose Side(const Eigen::Vector3d& target) const;
  CameraPose Top() const;
  CameraPose Follow(const Eigen::Vector3d& target) const;

  WallPlane wall_;
  Eigen::Vector3d p_WB_start_;
  // low-passed targets of the tracking framings
  Eigen::Vector3d side_target_ = Eigen::Vector3d::Zero();
  Eigen::Vector3d follow_target_ = Eigen::Vector3d::Zero();
  double last_t_s_ = 0.0;
  bool initialised_ = false;
  CameraPose free_;
};

}  // namespace tacsim::render
