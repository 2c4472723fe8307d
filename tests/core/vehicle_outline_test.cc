// Unit: the vehicle outline's plane clearance against hand geometry (box, disks, legs).
#include "core/vehicle_outline.h"

#include <gtest/gtest.h>

#include <cmath>

namespace tacsim {
namespace {

TEST(VehicleOutline, ClearanceFromAxisAlignedPlanes) {
  const VehicleOutline outline;
  // a wall 0.5 m ahead (-y_B), normal +y_B: the front rotor disks reach 0.174 + 0.127 m
  EXPECT_NEAR(OutlineClearance(outline, Eigen::Vector3d::UnitY(), Eigen::Vector3d(0, -0.5, 0)),
              0.5 - 0.301, 1e-12)
      << "front wall";
  // a floor 0.3 m below, normal +z_B: the feet (0.16 m down, 8 mm capsules) are the lowest
  EXPECT_NEAR(OutlineClearance(outline, Eigen::Vector3d::UnitZ(), Eigen::Vector3d(0, 0, -0.3)),
              0.3 - 0.168, 1e-12)
      << "floor";
  // a ceiling 0.2 m above, normal -z_B: the rotor disks' tops at 0.035 + 0.01 m
  EXPECT_NEAR(OutlineClearance(outline, -Eigen::Vector3d::UnitZ(), Eigen::Vector3d(0, 0, 0.2)),
              0.2 - 0.045, 1e-12)
      << "ceiling";
  // a plane through the body origin: the outline reaches 0.301 m through it
  EXPECT_NEAR(OutlineClearance(outline, Eigen::Vector3d::UnitX(), Eigen::Vector3d::Zero()), -0.301,
              1e-12);
}

TEST(VehicleOutline, DiagonalWallMeetsARotorDiskFirst) {
  const VehicleOutline outline;
  // normal along (1, 1)/sqrt2: the rotor at (-arm, -arm) reaches arm * sqrt2 + radius
  const Eigen::Vector3d n_B = Eigen::Vector3d(1, 1, 0).normalized();
  const Eigen::Vector3d p_B = -0.6 * n_B;
  EXPECT_NEAR(OutlineClearance(outline, n_B, p_B), 0.6 - (0.174 * std::sqrt(2.0) + 0.127), 1e-12);
}

TEST(VehicleOutline, ScenarioValuesReplaceTheArmAndTheLegs) {
  const VehicleOutline outline = MakeVehicleOutline(0.2, 0.18);
  EXPECT_EQ(outline.rotor_arm_m, 0.2);
  EXPECT_EQ(outline.leg_bottom_z_m, -0.18);
  EXPECT_NEAR(OutlineClearance(outline, Eigen::Vector3d::UnitZ(), Eigen::Vector3d(0, 0, -0.3)),
              0.3 - 0.188, 1e-12);
}

}  // namespace
}  // namespace tacsim
