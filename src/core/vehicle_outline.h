#pragma once
// The vehicle body's collision outline (frame, rotor disks, landing legs) in B, MuJoCo-free: the
// model's collision geoms are generated from it (sim/model_builder.cc), so the simulator's crash
// check and the onboard approach turn's clearance limit measure the same shapes.

#include <Eigen/Core>

namespace tacsim {

/// Collision shapes of the X500-class body, in B (x left, y back, z up). The defaults are the
/// X500 V2's: 0.174 m rotor arms, 10-inch rotor disks, legs 0.16 m below the body origin.
struct VehicleOutline {
  Eigen::Vector3d frame_half_m{0.09, 0.09, 0.03};  ///< half sizes of the frame box about B
  double rotor_arm_m = 0.174;                      ///< rotor disks at (+-arm, +-arm, rotor_z)
  double rotor_z_m = 0.035;
  double rotor_radius_m = 0.127;
  double rotor_half_thickness_m = 0.01;
  double leg_offset_m = 0.12;  ///< legs at (+-offset, +-offset), vertical capsules
  double leg_top_z_m = -0.02;
  double leg_bottom_z_m = -0.16;  ///< minus the body origin's height above the feet
  double leg_radius_m = 0.008;
};

/// The default outline with the scenario's rotor arm and leg height.
VehicleOutline MakeVehicleOutline(double rotor_arm_m, double leg_height_m);

/// Signed distance [m] from a plane to the outline's nearest point, along the plane's unit
/// normal n_B (pointing to the side the vehicle should stay on): > 0 clear, < 0 the outline
/// reaches through the plane. p_B is a point of the plane; both in B.
double OutlineClearance(const VehicleOutline& outline, const Eigen::Vector3d& n_B,
                        const Eigen::Vector3d& p_B);

}  // namespace tacsim
