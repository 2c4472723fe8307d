#pragma once
// End-effector kinematics of the paper (eqs 5-7, 10), in the paper's convention:
//   p_BE(d) = p_BE0 - e_y * d      (d <= 0 in compression shortens the arm)
//   R_BE    = Rz(theta)
//   p_WO    = p_WB + R_WB * (p_BE(d) + Rz(theta) * p_EO),  R_WO = R_WB * Rz(theta)

#include <Eigen/Core>

namespace tacsim {

/// Fixed translations of the end-effector (paper eq 15; the authors' CAD values).
struct EeGeometry {
  Eigen::Vector3d p_BE0_m{0.0, -0.429, -0.067};         ///< body -> pivot at d = 0, in B
  Eigen::Vector3d p_EO_m{-0.02044, -0.0423, -0.01688};  ///< pivot -> sensing-ball tip, in E
};

struct EePose {
  Eigen::Vector3d p_WO = Eigen::Vector3d::Zero();
  Eigen::Matrix3d R_WO = Eigen::Matrix3d::Identity();
};

/// Body -> pivot in B for a linear displacement d (eq 7).
Eigen::Vector3d PivotInBody(const EeGeometry& geometry, double d_m);

/// Body -> TCP in B (the bracket of eq 5).
Eigen::Vector3d TcpInBody(const EeGeometry& geometry, double d_m, double theta_rad);

/// Forward kinematics (eq 10): TCP pose from the body pose and the joints.
EePose ForwardKinematics(const EeGeometry& geometry, const Eigen::Vector3d& p_WB,
                         const Eigen::Matrix3d& R_WB, double d_m, double theta_rad);

/// Inverse kinematics (eq 5): body position from the TCP position, the body orientation and the
/// joints. Exact inverse of ForwardKinematics.
Eigen::Vector3d BodyFromTcp(const EeGeometry& geometry, const Eigen::Vector3d& p_AO,
                            const Eigen::Matrix3d& R_AB, double d_m, double theta_rad);

}  // namespace tacsim
