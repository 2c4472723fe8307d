// Elementary rotations, WrapAngle and YawOf against hand-computed values.

#include "core/rotation.h"

#include <gtest/gtest.h>

#include <cmath>

namespace tacsim {
namespace {

constexpr double kTol = 1e-12;

void ExpectVectorNear(const Eigen::Vector3d& actual, const Eigen::Vector3d& expected,
                      const char* what) {
  for (int i = 0; i < 3; ++i) {
    EXPECT_NEAR(actual[i], expected[i], kTol) << what << " [" << i << "]";
  }
}

TEST(RotationTest, QuarterTurnsMapAxesRightHanded) {
  const double q = kPi / 2;
  // Rx(+90): y -> z, z -> -y
  ExpectVectorNear(Rx(q) * Eigen::Vector3d::UnitY(), Eigen::Vector3d::UnitZ(), "Rx(90) e_y");
  ExpectVectorNear(Rx(q) * Eigen::Vector3d::UnitZ(), -Eigen::Vector3d::UnitY(), "Rx(90) e_z");
  // Ry(+90): z -> x, x -> -z
  ExpectVectorNear(Ry(q) * Eigen::Vector3d::UnitZ(), Eigen::Vector3d::UnitX(), "Ry(90) e_z");
  ExpectVectorNear(Ry(q) * Eigen::Vector3d::UnitX(), -Eigen::Vector3d::UnitZ(), "Ry(90) e_x");
  // Rz(+90): x -> y, y -> -x
  ExpectVectorNear(Rz(q) * Eigen::Vector3d::UnitX(), Eigen::Vector3d::UnitY(), "Rz(90) e_x");
  ExpectVectorNear(Rz(q) * Eigen::Vector3d::UnitY(), -Eigen::Vector3d::UnitX(), "Rz(90) e_y");
}

TEST(RotationTest, ThirtyDegreeEntries) {
  const double a = 30.0 * kDegToRad;
  const double c = std::sqrt(3.0) / 2.0, s = 0.5;
  // Rz(30) e_x = (cos 30, sin 30, 0)
  ExpectVectorNear(Rz(a) * Eigen::Vector3d::UnitX(), Eigen::Vector3d(c, s, 0), "Rz(30) e_x");
  // Ry(30) e_x = (cos 30, 0, -sin 30)
  ExpectVectorNear(Ry(a) * Eigen::Vector3d::UnitX(), Eigen::Vector3d(c, 0, -s), "Ry(30) e_x");
  // Rx(30) e_y = (0, cos 30, sin 30)
  ExpectVectorNear(Rx(a) * Eigen::Vector3d::UnitY(), Eigen::Vector3d(0, c, s), "Rx(30) e_y");
}

TEST(RotationTest, OrthonormalAndComposable) {
  for (double a : {-2.5, -0.3, 0.0, 0.7, 3.0}) {
    for (const Eigen::Matrix3d& R : {Rx(a), Ry(a), Rz(a)}) {
      EXPECT_NEAR((R.transpose() * R - Eigen::Matrix3d::Identity()).norm(), 0.0, kTol)
          << "R^T R - I at angle " << a;
      EXPECT_NEAR(R.determinant(), 1.0, kTol) << "det R at angle " << a;
    }
    EXPECT_NEAR((Rz(a) * Rz(0.4) - Rz(a + 0.4)).norm(), 0.0, kTol) << "Rz(a) Rz(b) - Rz(a+b)";
    EXPECT_NEAR((Ry(a).transpose() - Ry(-a)).norm(), 0.0, kTol) << "Ry(a)^T - Ry(-a)";
  }
}

TEST(RotationTest, WrapAngleIsHalfOpenMinusPiToPi) {
  EXPECT_NEAR(WrapAngle(0.5), 0.5, kTol) << "wrap(0.5)";
  EXPECT_NEAR(WrapAngle(-0.5), -0.5, kTol) << "wrap(-0.5)";
  EXPECT_NEAR(WrapAngle(kPi), -kPi, kTol) << "wrap(pi) must be -pi (half-open)";
  EXPECT_NEAR(WrapAngle(-kPi), -kPi, kTol) << "wrap(-pi)";
  EXPECT_NEAR(WrapAngle(3 * kPi + 0.2), -kPi + 0.2, 1e-9) << "wrap(3 pi + 0.2)";
  EXPECT_NEAR(WrapAngle(2 * kPi + 0.1), 0.1, 1e-12) << "wrap(2 pi + 0.1)";
  EXPECT_NEAR(WrapAngle(-1.5 * kPi), 0.5 * kPi, 1e-12) << "wrap(-3 pi / 2)";
  EXPECT_NEAR(WrapAngle(190.0 * kDegToRad), -170.0 * kDegToRad, 1e-12) << "wrap(190 deg)";
  EXPECT_NEAR(WrapAngle(-7.0 * kPi + 0.25), 0.25 - kPi, 1e-9) << "wrap(-7 pi + 0.25)";
  for (double a = -20.0; a < 20.0; a += 0.37) {
    const double w = WrapAngle(a);
    EXPECT_GE(w, -kPi) << "wrap lower bound at " << a;
    EXPECT_LT(w, kPi) << "wrap upper bound at " << a;
    EXPECT_NEAR(std::remainder(w - a, 2 * kPi), 0.0, 1e-9) << "wrap keeps the angle mod 2 pi";
  }
}

TEST(RotationTest, YawOfIgnoresTiltAboutTheFramesOwnX) {
  const double yaw = 40.0 * kDegToRad;
  EXPECT_NEAR(YawOf(Rz(yaw)), yaw, kTol) << "yaw of Rz(40 deg)";
  EXPECT_NEAR(YawOf(Rz(-170.0 * kDegToRad)), -170.0 * kDegToRad, kTol) << "yaw of Rz(-170 deg)";
  // a roll about the frame's own x axis does not move its x axis
  EXPECT_NEAR(YawOf(Rz(yaw) * Rx(0.3)), yaw, kTol) << "yaw of Rz(40 deg) Rx(0.3)";
  // a tilt about y lifts x but keeps its horizontal projection direction
  EXPECT_NEAR(YawOf(Rz(yaw) * Ry(0.4)), yaw, kTol) << "yaw of Rz(40 deg) Ry(0.4)";
  EXPECT_NEAR((YawOnly(Rz(yaw) * Ry(0.2)) - Rz(yaw)).norm(), 0.0, kTol) << "YawOnly";
}

}  // namespace
}  // namespace tacsim
