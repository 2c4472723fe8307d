#pragma once
// How close the vehicle comes to a wall its end-effector plate lies flat on, from the joints
// alone: the wall plane is the plate's (through the ball tip p_EO, normal Rz(theta) e_y in B,
// eq 10's frames), and the body's collision outline (core/vehicle_outline.h, the shapes the
// simulator's crash check tests) is measured against it. The approach turn stops on it.

#include "core/kinematics.h"
#include "core/vehicle_outline.h"

namespace tacsim::control {

/// Clearance [m] between the outline and the wall the plate lies flat on at joints (d, theta):
/// > 0 clear, < 0 a rotor disk, the frame or a leg would reach through it.
double FlatPlateWallClearance(const VehicleOutline& outline, const EeGeometry& geometry, double d_m,
                              double theta_rad);

/// The largest |theta| [rad] (within 90 deg) at which that clearance is still margin_m, for
/// either sign of theta: beyond it the wall is turned so far that the outline comes closer.
/// 0 when the clearance is below margin_m even at theta = 0.
double ClearanceLimitTheta(const VehicleOutline& outline, const EeGeometry& geometry, double d_m,
                           double margin_m);

}  // namespace tacsim::control
