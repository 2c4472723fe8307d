// Unit: the approach turn's clearance model against hand geometry. With the plate flat on the
// wall, the wall plane lies 42.3 mm (p_EO's y) ahead of the pivot with normal Rz(theta) e_y, so
// the front rotor disk on the side the wall turns toward keeps
//   c(theta) = 0.0423 + (0.255 - |d|) cos(theta) - 0.174 sin(theta) - 0.127   [m]
// (its centre 0.174 m beside and 0.255 m behind the pivot at d = 0, disk radius 0.127 m).
#include "control/turn_clearance.h"

#include <gtest/gtest.h>

#include <cmath>

#include "core/rotation.h"

namespace tacsim::control {
namespace {

double HandClearance(double d_m, double theta_rad) {
  return 0.0423 + (0.255 + d_m) * std::cos(std::abs(theta_rad)) -
         0.174 * std::sin(std::abs(theta_rad)) - 0.127;
}

// c(theta) = margin solved in closed form: R cos(theta + phi) = margin + 0.127 - 0.0423
double HandLimit(double d_m, double margin_m) {
  const double back_m = 0.255 + d_m;
  return std::acos((margin_m + 0.127 - 0.0423) / std::hypot(back_m, 0.174)) -
         std::atan2(0.174, back_m);
}

TEST(TurnClearance, FlatPlateClearanceIsTheFrontRotorDisksDistance) {
  const VehicleOutline outline;
  const EeGeometry geometry;
  for (double d_m : {0.0, -0.01, -0.02}) {
    for (double theta_deg : {0.0, 10.0, -10.0, 25.0, -25.0, 38.0}) {
      const double theta_rad = theta_deg * kDegToRad;
      EXPECT_NEAR(FlatPlateWallClearance(outline, geometry, d_m, theta_rad),
                  HandClearance(d_m, theta_rad), 1e-12)
          << "clearance at d = " << d_m << " m, theta = " << theta_deg << " deg";
    }
  }
}

TEST(TurnClearance, LimitIsWhereTheRotorDiskKeepsTheMargin) {
  const VehicleOutline outline;
  const EeGeometry geometry;
  // the rotor reach: 39.8 deg at d = 0 (the ~40 deg where a rotor meets the wall)
  EXPECT_NEAR(ClearanceLimitTheta(outline, geometry, 0.0, 0.0), HandLimit(0.0, 0.0), 1e-9)
      << "rotor reach at d = 0 [rad]";
  EXPECT_NEAR(ClearanceLimitTheta(outline, geometry, 0.0, 0.0) / kDegToRad, 39.8, 0.05);
  EXPECT_NEAR(ClearanceLimitTheta(outline, geometry, -0.01, 0.03), HandLimit(-0.01, 0.03), 1e-9)
      << "3 cm clearance limit at d = -10 mm [rad]";
  // a margin the vehicle cannot keep even facing the wall squarely
  EXPECT_EQ(ClearanceLimitTheta(outline, geometry, 0.0, 0.2), 0.0);
  // a longer rotor arm reaches the wall at a smaller angle
  EXPECT_LT(ClearanceLimitTheta(MakeVehicleOutline(0.2, 0.16), geometry, 0.0, 0.0),
            ClearanceLimitTheta(outline, geometry, 0.0, 0.0));
}

}  // namespace
}  // namespace tacsim::control
