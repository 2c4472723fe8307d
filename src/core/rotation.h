#pragma once
// Elementary rotations, angle wrapping and yaw extraction (right-handed, paper Table I).

#include <Eigen/Core>
#include <Eigen/Geometry>

namespace tacsim {

constexpr double kPi = 3.14159265358979323846;
constexpr double kDegToRad = kPi / 180.0;
constexpr double kRadToDeg = 180.0 / kPi;
constexpr double kGravity_mps2 = 9.81;

Eigen::Matrix3d Rx(double angle_rad);
Eigen::Matrix3d Ry(double angle_rad);
Eigen::Matrix3d Rz(double angle_rad);

/// Wraps an angle to [-pi, pi).
double WrapAngle(double angle_rad);

/// Heading of a frame's x axis projected on the horizontal plane: atan2(R(1,0), R(0,0)).
double YawOf(const Eigen::Matrix3d& R_WA);

/// Rotation about the world z axis that best matches R_WA's heading (tilt removed).
inline Eigen::Matrix3d YawOnly(const Eigen::Matrix3d& R_WA) { return Rz(YawOf(R_WA)); }

}  // namespace tacsim
