#pragma once
// Rotation-vector maps (SO(3) log and exp) on unit quaternions, used by the trackball model, the
// attitude filter and the mocap noise.

#include <Eigen/Core>
#include <Eigen/Geometry>
#include <cmath>

namespace tacsim::sensors {

/// Rotation vector (unit axis times angle, angle in [0, pi]) of the unit quaternion `q` [rad].
/// q and -q give the same result (the shorter rotation).
inline Eigen::Vector3d RotationVector(const Eigen::Quaterniond& q) {
  const double sign = q.w() < 0.0 ? -1.0 : 1.0;
  const Eigen::Vector3d v = sign * q.vec();
  const double s = v.norm();
  if (s == 0.0) return Eigen::Vector3d::Zero();
  // atan2 stays accurate for tiny s, so no small-angle branch is needed
  const double angle = 2.0 * std::atan2(s, sign * q.w());
  return (angle / s) * v;
}

/// Unit quaternion of the rotation vector `r` [rad] (inverse of RotationVector).
inline Eigen::Quaterniond QuaternionFromRotationVector(const Eigen::Vector3d& r) {
  const double angle = r.norm();
  if (angle == 0.0) return Eigen::Quaterniond::Identity();
  const double k = std::sin(0.5 * angle) / angle;
  return Eigen::Quaterniond(std::cos(0.5 * angle), k * r.x(), k * r.y(), k * r.z());
}

}  // namespace tacsim::sensors
