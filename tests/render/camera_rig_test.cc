// Unit: camera framings as MuJoCo free-camera parameters; no camera is ever behind the wall
//, for any wall yaw and body position.
#include "render/camera_rig.h"

#include <gtest/gtest.h>

#include <Eigen/Geometry>
#include <cmath>

namespace tacsim::render {
namespace {

constexpr double kDegToRad = M_PI / 180.0;

// the wall of the scenario (docs/scenarios.md): surface through (x, y), facing the UAV at yaw 0
WallPlane MakeWall(double yaw_deg, double x = 0.0, double y = 2.0) {
  const double yaw = yaw_deg * kDegToRad;
  WallPlane wall;
  wall.p_W = Eigen::Vector3d(x, y, 0.0);
  // S: x left, y normal toward the UAV, z up; at yaw 0 the normal is -y_W
  const Eigen::Vector3d normal(std::sin(yaw), -std::cos(yaw), 0.0);
  const Eigen::Vector3d up = Eigen::Vector3d::UnitZ();
  wall.R_WS.col(0) = normal.cross(up);
  wall.R_WS.col(1) = normal;
  wall.R_WS.col(2) = up;
  return wall;
}

Eigen::Vector3d Forward(const CameraPose& pose) {
  return (pose.lookat - CameraPosition(pose)).normalized();
}

TEST(CameraPose, PositionAndLookAtAreInverse) {
  const Eigen::Vector3d camera(1.0, -2.0, 1.5), target(0.2, 0.5, 1.0);
  const CameraPose pose = LookAt(camera, target);
  EXPECT_NEAR((CameraPosition(pose) - camera).norm(), 0.0, 1e-12);
  EXPECT_NEAR(pose.distance_m, (target - camera).norm(), 1e-12);
  EXPECT_LT(pose.elevation_deg, 0.0) << "looking down at a lower target";
}

TEST(CameraPose, VerticalViewKeepsTheAzimuthHint) {
  const CameraPose pose = LookAt(Eigen::Vector3d(0, 0, 5), Eigen::Vector3d(0, 0, 1), 37.0);
  EXPECT_DOUBLE_EQ(pose.azimuth_deg, 37.0);
  EXPECT_NEAR(pose.elevation_deg, -90.0, 1e-9);
}

TEST(KeepInFrontOfWall, LeavesACameraInFrontUntouched) {
  const WallPlane wall = MakeWall(0.0);
  const CameraPose pose = LookAt(Eigen::Vector3d(1.0, 0.0, 1.5), Eigen::Vector3d(0, 1.5, 1.0));
  const CameraPose kept = KeepInFrontOfWall(pose, wall);
  EXPECT_EQ(kept.distance_m, pose.distance_m);
  EXPECT_EQ(kept.azimuth_deg, pose.azimuth_deg);
  EXPECT_EQ(kept.elevation_deg, pose.elevation_deg);
}

TEST(KeepInFrontOfWall, PullsACameraBehindTheWallOut) {
  for (double yaw_deg : {-30.0, -10.0, 0.0, 15.0, 45.0}) {
    const WallPlane wall = MakeWall(yaw_deg);
    const Eigen::Vector3d target = wall.p_W + 0.5 * wall.normal() + Eigen::Vector3d(0, 0, 1);
    // an orbit that swung the camera 1 m into the wall
    const Eigen::Vector3d behind = wall.p_W - 1.0 * wall.normal() + 0.8 * wall.left();
    const CameraPose kept = KeepInFrontOfWall(LookAt(behind, target), wall, 0.3);
    EXPECT_GE(wall.SignedDistance(CameraPosition(kept)), 0.3 - 1e-9) << "yaw " << yaw_deg;
    EXPECT_NEAR((kept.lookat - target).norm(), 0.0, 1e-12) << "the target was in front";
  }
}

TEST(KeepInFrontOfWall, KeepsTheCameraAboveTheFloor) {
  const WallPlane wall = MakeWall(0.0);
  const CameraPose pose = LookAt(Eigen::Vector3d(0, -1, -0.5), Eigen::Vector3d(0, 1, 1));
  EXPECT_GE(CameraPosition(KeepInFrontOfWall(pose, wall)).z(), 0.05 - 1e-9);
}

TEST(CameraRig, NoFramingIsEverBehindTheWall) {
  for (double yaw_deg : {-20.0, -10.0, 0.0, 15.0, 30.0}) {
    const WallPlane wall = MakeWall(yaw_deg);
    CameraRig rig(wall, Eigen::Vector3d(0, 0, 0.16));
    // a flight from take-off to the wall and along it, 0.05 s apart
    for (int k = 0; k <= 400; ++k) {
      const double t = 0.05 * k;
      const double s = std::max(0.35, 2.0 - 0.01 * k);  // distance to the wall
      const Eigen::Vector3d p_WB = wall.p_W + s * wall.normal() + (0.002 * k) * wall.left() +
                                   Eigen::Vector3d(0, 0, std::min(1.8, 0.16 + 0.02 * k));
      for (CameraMode mode : {CameraMode::kSide, CameraMode::kTop, CameraMode::kFollow}) {
        const CameraPose pose = rig.Update(mode, p_WB, t);
        EXPECT_GE(wall.SignedDistance(CameraPosition(pose)), 0.3 - 1e-9)
            << ToString(mode) << " yaw " << yaw_deg << " t " << t;
      }
    }
  }
}

TEST(CameraRig, SideViewLooksAlongTheWall) {
  const WallPlane wall = MakeWall(15.0);
  CameraRig rig(wall, Eigen::Vector3d(0, 0, 0.16));
  const Eigen::Vector3d p_WB = wall.p_W + 0.45 * wall.normal() + Eigen::Vector3d(0, 0, 1.8);
  const CameraPose pose = rig.Update(CameraMode::kSide, p_WB, 0.0);
  const Eigen::Vector3d forward = Forward(pose);
  // mostly along the surface (the wall's x axis), a little toward it
  EXPECT_GT(std::abs(forward.dot(wall.left())), 0.85);
  EXPECT_LT(forward.dot(wall.normal()), 0.0);
  EXPECT_LT((pose.lookat - p_WB).norm(), 0.5) << "the drone is near the image centre";
}

TEST(CameraRig, TopViewPutsTheWallAtTheTopOfTheImage) {
  const WallPlane wall = MakeWall(-10.0);
  CameraRig rig(wall, Eigen::Vector3d(0, 0, 0.16));
  const CameraPose pose = rig.Update(CameraMode::kTop, Eigen::Vector3d(0, 0, 0.16), 0.0);
  EXPECT_DOUBLE_EQ(pose.elevation_deg, -90.0);
  // looking straight down, MuJoCo's screen up is (cos az, sin az, 0): toward the wall
  const Eigen::Vector3d screen_up(std::cos(pose.azimuth_deg * kDegToRad),
                                  std::sin(pose.azimuth_deg * kDegToRad), 0.0);
  EXPECT_NEAR(screen_up.dot(-wall.normal()), 1.0, 1e-9);
}

TEST(CameraRig, FollowTracksTheBodySmoothlyAndDeterministically) {
  const WallPlane wall = MakeWall(0.0);
  CameraRig a(wall, Eigen::Vector3d::Zero()), b(wall, Eigen::Vector3d::Zero());
  const Eigen::Vector3d start(0, 0.5, 1.0), jump(0.5, 0.5, 1.0);
  a.Update(CameraMode::kFollow, start, 0.0);
  const CameraPose after_jump = a.Update(CameraMode::kFollow, jump, 0.033);
  EXPECT_GT((after_jump.lookat - start).norm(), 0.0);
  EXPECT_LT((after_jump.lookat - start).norm(), 0.5) << "low-passed, not a jump";
  CameraPose settled;
  for (int k = 2; k < 100; ++k) settled = a.Update(CameraMode::kFollow, jump, 0.033 * k);
  EXPECT_NEAR((settled.lookat - jump).norm(), 0.0, 1e-6);
  b.Update(CameraMode::kFollow, start, 0.0);
  const CameraPose repeat = b.Update(CameraMode::kFollow, jump, 0.033);
  EXPECT_EQ(repeat.lookat, after_jump.lookat) << "simulated time only: reproducible";
}

TEST(CameraRig, FreeCameraIsClampedToo) {
  const WallPlane wall = MakeWall(0.0);
  CameraRig rig(wall, Eigen::Vector3d::Zero());
  rig.SetFree(LookAt(Eigen::Vector3d(0, 4.0, 1.0), Eigen::Vector3d(0, 1.0, 1.0)));
  const CameraPose pose = rig.Update(CameraMode::kFree, Eigen::Vector3d(0, 1, 1), 0.0);
  EXPECT_GE(wall.SignedDistance(CameraPosition(pose)), 0.3 - 1e-9);
}

}  // namespace
}  // namespace tacsim::render
