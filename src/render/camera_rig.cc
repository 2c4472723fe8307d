#include "render/camera_rig.h"

#include <algorithm>
#include <cmath>

namespace tacsim::render {
namespace {

constexpr double kRadToDeg = 180.0 / M_PI;
constexpr double kDegToRad = M_PI / 180.0;

// framing offsets in the wall frame [m] (left, normal, up)
constexpr double kSideLeft = 1.9, kSideNormal = 0.7, kSideUp = 0.3;
constexpr double kFollowLeft = 0.5, kFollowNormal = 1.4, kFollowUp = 0.6;
// the side view looks from the body toward the wall by this share of its distance, at most
// kSideTowardWallMax_m, so the wall stays in view during the approach and the drone stays large
constexpr double kSideTowardWall = 0.4, kSideTowardWallMax_m = 0.5;
// low-pass time constants of the tracking framings [s] (simulated time)
constexpr double kSideTau = 0.5, kFollowTau = 0.15;
// the top view looks at the flight altitude band from above
constexpr double kTopLookatHeight = 0.9;

Eigen::Vector3d Forward(double azimuth_deg, double elevation_deg) {
  const double az = azimuth_deg * kDegToRad, el = elevation_deg * kDegToRad;
  return {std::cos(el) * std::cos(az), std::cos(el) * std::sin(az), std::sin(el)};
}

Eigen::Vector3d LowPass(const Eigen::Vector3d& state, const Eigen::Vector3d& input, double dt_s,
                        double tau_s) {
  const double alpha = 1.0 - std::exp(-dt_s / tau_s);
  return state + alpha * (input - state);
}

}  // namespace

Eigen::Vector3d CameraPosition(const CameraPose& pose) {
  return pose.lookat - pose.distance_m * Forward(pose.azimuth_deg, pose.elevation_deg);
}

CameraPose LookAt(const Eigen::Vector3d& p_camera, const Eigen::Vector3d& p_target,
                  double azimuth_hint_deg) {
  CameraPose pose;
  pose.lookat = p_target;
  const Eigen::Vector3d v = p_target - p_camera;
  pose.distance_m = v.norm();
  if (pose.distance_m < 1e-9) {
    pose.azimuth_deg = azimuth_hint_deg;
    return pose;
  }
  const Eigen::Vector3d f = v / pose.distance_m;
  pose.elevation_deg = std::asin(std::clamp(f.z(), -1.0, 1.0)) * kRadToDeg;
  pose.azimuth_deg =
      std::hypot(f.x(), f.y()) < 1e-9 ? azimuth_hint_deg : std::atan2(f.y(), f.x()) * kRadToDeg;
  return pose;
}

CameraPose KeepInFrontOfWall(const CameraPose& pose, const WallPlane& wall, double margin_m,
                             double floor_margin_m) {
  const Eigen::Vector3d n = wall.normal();
  Eigen::Vector3d lookat = pose.lookat;
  Eigen::Vector3d camera = CameraPosition(pose);
  bool moved = false;
  const double s_lookat = wall.SignedDistance(lookat);
  if (s_lookat < margin_m) {
    lookat += (margin_m - s_lookat) * n;
    moved = true;
  }
  const double s_camera = wall.SignedDistance(camera);
  if (s_camera < margin_m) {
    camera += (margin_m - s_camera) * n;
    moved = true;
  }
  if (camera.z() < floor_margin_m) {
    camera.z() = floor_margin_m;
    moved = true;
  }
  if (!moved) return pose;
  // a camera pushed onto its lookat point backs off along the normal
  if ((lookat - camera).norm() < 0.05) camera += 0.5 * n;
  return LookAt(camera, lookat, pose.azimuth_deg);
}

CameraRig::CameraRig(const WallPlane& wall, const Eigen::Vector3d& p_WB_start)
    : wall_(wall), p_WB_start_(p_WB_start) {
  free_ = Top();
}

CameraPose CameraRig::Side(const Eigen::Vector3d& target) const {
  const Eigen::Vector3d camera = target + kSideLeft * wall_.left() + kSideNormal * wall_.normal() +
                                 kSideUp * Eigen::Vector3d::UnitZ();
  return LookAt(camera, target);
}

CameraPose CameraRig::Top() const {
  const Eigen::Vector3d n = wall_.normal();
  const double s_start = wall_.SignedDistance(p_WB_start_);
  const Eigen::Vector3d foot = p_WB_start_ - s_start * n;
  CameraPose pose;
  pose.lookat = 0.5 * (p_WB_start_ + foot);
  pose.lookat.z() = kTopLookatHeight;
  pose.distance_m = std::max(3.5, 1.6 * std::abs(s_start) + 2.0);
  pose.elevation_deg = -90.0;
  // straight down, the screen's up is the azimuth direction: the wall at the top of the image
  pose.azimuth_deg = std::atan2(-n.y(), -n.x()) * kRadToDeg;
  return pose;
}

CameraPose CameraRig::Follow(const Eigen::Vector3d& target) const {
  const Eigen::Vector3d camera = target + kFollowLeft * wall_.left() +
                                 kFollowNormal * wall_.normal() +
                                 kFollowUp * Eigen::Vector3d::UnitZ();
  return LookAt(camera, target);
}

CameraPose CameraRig::Update(CameraMode mode, const Eigen::Vector3d& p_WB, double t_s) {
  const double toward_wall_m =
      std::clamp(kSideTowardWall * wall_.SignedDistance(p_WB), 0.0, kSideTowardWallMax_m);
  const Eigen::Vector3d side_target = p_WB - toward_wall_m * wall_.normal();
  const double dt_s = t_s - last_t_s_;
  if (!initialised_ || dt_s < 0.0) {
    side_target_ = side_target;
    follow_target_ = p_WB;
    initialised_ = true;
  } else {
    side_target_ = LowPass(side_target_, side_target, dt_s, kSideTau);
    follow_target_ = LowPass(follow_target_, p_WB, dt_s, kFollowTau);
  }
  last_t_s_ = t_s;
  CameraPose pose;
  switch (mode) {
    case CameraMode::kSide:
      pose = Side(side_target_);
      break;
    case CameraMode::kTop:
      pose = Top();
      break;
    case CameraMode::kFollow:
      pose = Follow(follow_target_);
      break;
    case CameraMode::kFree:
      pose = free_;
      break;
  }
  return KeepInFrontOfWall(pose, wall_);
}

}  // namespace tacsim::render
