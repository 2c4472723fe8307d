// End-effector kinematics (paper eqs 5-7, 10) against hand-computed values, and FK/IK round trips.

#include "core/kinematics.h"

#include <gtest/gtest.h>

#include <cmath>

#include "core/rng.h"
#include "core/rotation.h"

namespace tacsim {
namespace {

// paper eq 15 and the authors' CAD values
constexpr double kBE0x = 0.0, kBE0y = -0.429, kBE0z = -0.067;
constexpr double kEOx = -0.02044, kEOy = -0.0423, kEOz = -0.01688;

TEST(KinematicsTest, DefaultGeometryIsThePapers) {
  const EeGeometry g;
  EXPECT_DOUBLE_EQ(g.p_BE0_m.x(), kBE0x) << "p_BE0.x";
  EXPECT_DOUBLE_EQ(g.p_BE0_m.y(), kBE0y) << "p_BE0.y";
  EXPECT_DOUBLE_EQ(g.p_BE0_m.z(), kBE0z) << "p_BE0.z";
  EXPECT_DOUBLE_EQ(g.p_EO_m.x(), kEOx) << "p_EO.x";
  EXPECT_DOUBLE_EQ(g.p_EO_m.y(), kEOy) << "p_EO.y";
  EXPECT_DOUBLE_EQ(g.p_EO_m.z(), kEOz) << "p_EO.z";
}

TEST(KinematicsTest, CompressionShortensTheArmAlongYb) {
  const EeGeometry g;
  // eq 7: d = -3 mm moves the pivot 3 mm toward the body; the arm points along -y_B
  const Eigen::Vector3d p_BE = PivotInBody(g, -0.003);
  EXPECT_NEAR(p_BE.x(), 0.0, 1e-15) << "p_BE.x at d = -3 mm";
  EXPECT_NEAR(p_BE.y(), -0.426, 1e-15) << "p_BE.y at d = -3 mm (arm 3 mm shorter)";
  EXPECT_NEAR(p_BE.z(), -0.067, 1e-15) << "p_BE.z at d = -3 mm";
  EXPECT_NEAR(PivotInBody(g, 0.0).y(), -0.429, 1e-15) << "p_BE.y at d = 0";
}

TEST(KinematicsTest, TcpInBodyNeutralAndQuarterTurn) {
  const EeGeometry g;
  // theta = 0, d = 0: p_BE0 + p_EO = (-0.02044, -0.4713, -0.08388) (the authors' CAD values)
  const Eigen::Vector3d p0 = TcpInBody(g, 0.0, 0.0);
  EXPECT_NEAR(p0.x(), -0.02044, 1e-12) << "p_BO.x neutral";
  EXPECT_NEAR(p0.y(), -0.4713, 1e-12) << "p_BO.y neutral";
  EXPECT_NEAR(p0.z(), -0.08388, 1e-12) << "p_BO.z neutral";
  // d = -3 mm setpoint: y = -0.4683
  EXPECT_NEAR(TcpInBody(g, -0.003, 0.0).y(), -0.4683, 1e-12) << "p_BO.y at d = -3 mm";
  // theta = +90 deg: Rz(90) (x, y, z) = (-y, x, z), so p_EO -> (0.0423, -0.02044, -0.01688)
  const Eigen::Vector3d p90 = TcpInBody(g, 0.0, kPi / 2);
  EXPECT_NEAR(p90.x(), 0.0423, 1e-12) << "p_BO.x at theta = 90 deg";
  EXPECT_NEAR(p90.y(), -0.429 - 0.02044, 1e-12) << "p_BO.y at theta = 90 deg";
  EXPECT_NEAR(p90.z(), -0.067 - 0.01688, 1e-12) << "p_BO.z at theta = 90 deg";
  // theta = +10 deg: x = c*EOx - s*EOy, y = BE0y + s*EOx + c*EOy
  const double c = std::cos(10.0 * kDegToRad), s = std::sin(10.0 * kDegToRad);
  const Eigen::Vector3d p10 = TcpInBody(g, 0.0, 10.0 * kDegToRad);
  EXPECT_NEAR(p10.x(), c * kEOx - s * kEOy, 1e-12) << "p_BO.x at theta = 10 deg";
  EXPECT_NEAR(p10.y(), kBE0y + s * kEOx + c * kEOy, 1e-12) << "p_BO.y at theta = 10 deg";
}

TEST(KinematicsTest, ForwardKinematicsHandCase) {
  const EeGeometry g;
  // body at (1, 2, 3) yawed +90 deg in W: B's -y axis (the arm) points along W +x
  const Eigen::Vector3d p_WB(1.0, 2.0, 3.0);
  const EePose pose = ForwardKinematics(g, p_WB, Rz(kPi / 2), 0.0, 0.0);
  // Rz(90) (x, y, z) = (-y, x, z) applied to (-0.02044, -0.4713, -0.08388)
  EXPECT_NEAR(pose.p_WO.x(), 1.0 + 0.4713, 1e-12) << "p_WO.x";
  EXPECT_NEAR(pose.p_WO.y(), 2.0 - 0.02044, 1e-12) << "p_WO.y";
  EXPECT_NEAR(pose.p_WO.z(), 3.0 - 0.08388, 1e-12) << "p_WO.z";
  // R_WO = R_WB Rz(theta): with theta = 20 deg the TCP frame yaws by 90 + 20 deg
  const EePose pose20 = ForwardKinematics(g, p_WB, Rz(kPi / 2), 0.0, 20.0 * kDegToRad);
  EXPECT_NEAR(YawOf(pose20.R_WO), 110.0 * kDegToRad, 1e-12) << "yaw of R_WO";
}

TEST(KinematicsTest, InverseUndoesForwardOverRandomPosesAndJoints) {
  const EeGeometry g;
  RandomStream rng(2024, 77);
  for (int i = 0; i < 500; ++i) {
    const Eigen::Vector3d p_WB(rng.Uniform(-5, 5), rng.Uniform(-5, 5), rng.Uniform(0, 3));
    const Eigen::Matrix3d R_WB =
        Rz(rng.Uniform(-kPi, kPi)) * Ry(rng.Uniform(-0.5, 0.5)) * Rx(rng.Uniform(-0.5, 0.5));
    const double d_m = rng.Uniform(-0.05, 0.0);
    const double theta_rad = rng.Uniform(-kPi / 4, kPi / 4);
    const EePose pose = ForwardKinematics(g, p_WB, R_WB, d_m, theta_rad);
    const Eigen::Vector3d p_WB_back = BodyFromTcp(g, pose.p_WO, R_WB, d_m, theta_rad);
    ASSERT_LT((p_WB_back - p_WB).norm(), 1e-12) << "p_WB after FK then IK, case " << i;
    // the TCP lies at the arm length from the body whatever the attitude
    ASSERT_NEAR((pose.p_WO - p_WB).norm(), TcpInBody(g, d_m, theta_rad).norm(), 1e-12)
        << "|p_WO - p_WB|, case " << i;
    // R_WO^T R_WB = Rz(-theta)
    ASSERT_NEAR(YawOf(pose.R_WO.transpose() * R_WB), -theta_rad, 1e-12) << "R_OB yaw, case " << i;
  }
}

TEST(KinematicsTest, ForwardUndoesInverse) {
  const EeGeometry g;
  RandomStream rng(9, 78);
  for (int i = 0; i < 200; ++i) {
    const Eigen::Vector3d p_SO(rng.Uniform(-1, 1), 0.0, rng.Uniform(-1, 1));
    const Eigen::Matrix3d R_SB = Rz(rng.Uniform(-0.3, 0.3)) * Ry(rng.Uniform(-0.3, 0.3));
    const double d_m = rng.Uniform(-0.02, 0.0), theta_rad = rng.Uniform(-0.3, 0.3);
    const Eigen::Vector3d p_SB = BodyFromTcp(g, p_SO, R_SB, d_m, theta_rad);
    const EePose pose = ForwardKinematics(g, p_SB, R_SB, d_m, theta_rad);
    ASSERT_LT((pose.p_WO - p_SO).norm(), 1e-12) << "p_SO after IK then FK, case " << i;
  }
}

}  // namespace
}  // namespace tacsim
