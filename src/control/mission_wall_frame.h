#pragma once
// Wall-frame estimate at the first stable contact t_c (paper eqs 8-10):
//   R_WO = R_WB(t_c) Rz(theta(t_c))                           (eq 8)
//   R_WS = Rz(gamma_WO), gamma_WO = heading of the y axis of R_WO  (eq 9)
//   p_WO(t_c) = p_WB + R_WB (p_BE(d) + Rz(theta) p_EO)         (eq 10)
// The y axis is used (not x) because eq 9 assumes only that y_O is the wall normal; the heading of
// y_O is unaffected by a tilt of the body about that normal.

#include <Eigen/Core>

#include "core/kinematics.h"

namespace tacsim::control {

struct WallFrameEstimate {
  Eigen::Matrix3d R_WS = Eigen::Matrix3d::Identity();  ///< wall frame orientation in W
  Eigen::Vector3d p_WO_c = Eigen::Vector3d::Zero();    ///< origin of S: TCP at t_c, in W [m]
  double yaw_WS_rad = 0.0;                             ///< R_WS = Rz(yaw_WS_rad), in [-pi, pi)
};

/// Heading of a frame's y axis measured like a yaw: for R = Rz(a) it returns a (wrapped).
double YawOfYAxis(const Eigen::Matrix3d& R_WA);

/// Eqs 8-10 from the body pose (mocap) and the measured joints at t_c.
WallFrameEstimate EstimateWallFrame(const EeGeometry& geometry, const Eigen::Vector3d& p_WB,
                                    const Eigen::Matrix3d& R_WB, double d_m, double theta_rad);

}  // namespace tacsim::control
