#include "core/vehicle_outline.h"

#include <algorithm>
#include <cmath>
#include <limits>

namespace tacsim {
namespace {

// how far a vertical (z_B) cylinder or capsule reaches from its axis toward -n_B
double RadialReach(const Eigen::Vector3d& n_B, double radius_m) {
  return radius_m * std::hypot(n_B.x(), n_B.y());
}

}  // namespace

VehicleOutline MakeVehicleOutline(double rotor_arm_m, double leg_height_m) {
  VehicleOutline outline;
  outline.rotor_arm_m = rotor_arm_m;
  outline.leg_bottom_z_m = -leg_height_m;
  return outline;
}

double OutlineClearance(const VehicleOutline& outline, const Eigen::Vector3d& n_B,
                        const Eigen::Vector3d& p_B) {
  const double plane = n_B.dot(p_B);
  // the frame box: its centre less its support along -n_B
  double nearest = -n_B.cwiseAbs().dot(outline.frame_half_m);
  for (double sx : {-1.0, 1.0}) {
    for (double sy : {-1.0, 1.0}) {
      const Eigen::Vector3d rotor_B(sx * outline.rotor_arm_m, sy * outline.rotor_arm_m,
                                    outline.rotor_z_m);
      const double rotor = n_B.dot(rotor_B) - RadialReach(n_B, outline.rotor_radius_m) -
                           std::abs(n_B.z()) * outline.rotor_half_thickness_m;
      const Eigen::Vector3d top_B(sx * outline.leg_offset_m, sy * outline.leg_offset_m,
                                  outline.leg_top_z_m);
      const Eigen::Vector3d bottom_B(top_B.x(), top_B.y(), outline.leg_bottom_z_m);
      const double leg =
          std::min(n_B.dot(top_B), n_B.dot(bottom_B)) - outline.leg_radius_m * n_B.norm();
      nearest = std::min({nearest, rotor, leg});
    }
  }
  return nearest - plane;
}

}  // namespace tacsim
