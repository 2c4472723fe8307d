#include "core/kinematics.h"

#include "core/rotation.h"

namespace tacsim {

Eigen::Vector3d PivotInBody(const EeGeometry& geometry, double d_m) {
  return geometry.p_BE0_m - Eigen::Vector3d::UnitY() * d_m;
}

Eigen::Vector3d TcpInBody(const EeGeometry& geometry, double d_m, double theta_rad) {
  return PivotInBody(geometry, d_m) + Rz(theta_rad) * geometry.p_EO_m;
}

EePose ForwardKinematics(const EeGeometry& geometry, const Eigen::Vector3d& p_WB,
                         const Eigen::Matrix3d& R_WB, double d_m, double theta_rad) {
  EePose pose;
  pose.p_WO = p_WB + R_WB * TcpInBody(geometry, d_m, theta_rad);
  pose.R_WO = R_WB * Rz(theta_rad);
  return pose;
}

Eigen::Vector3d BodyFromTcp(const EeGeometry& geometry, const Eigen::Vector3d& p_AO,
                            const Eigen::Matrix3d& R_AB, double d_m, double theta_rad) {
  return p_AO - R_AB * TcpInBody(geometry, d_m, theta_rad);
}

}  // namespace tacsim
