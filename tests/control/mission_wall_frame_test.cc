#include "control/mission_wall_frame.h"

#include <gtest/gtest.h>

#include <cmath>
#include <ostream>
#include <string>

#include "core/rotation.h"

namespace tacsim::control {
namespace {

TEST(MissionWallFrameTest, WallAtZeroWithStraightJointByHand) {
  // body at (0.1, 1.5, 1.8), yaw 180 deg, theta = 0, d = -4 mm:
  // TcpInBody = (0, -0.429 + 0.004, -0.067) + (-0.02044, -0.0423, -0.01688)
  //           = (-0.02044, -0.4673, -0.08388); Rz(180) flips x and y:
  // p_WO = (0.1 + 0.02044, 1.5 + 0.4673, 1.8 - 0.08388) = (0.12044, 1.9673, 1.71612)
  const WallFrameEstimate wall =
      EstimateWallFrame(EeGeometry{}, Eigen::Vector3d(0.1, 1.5, 1.8), Rz(kPi), -0.004, 0.0);
  EXPECT_NEAR(wall.p_WO_c.x(), 0.12044, 1e-12) << "p_WO(t_c).x";
  EXPECT_NEAR(wall.p_WO_c.y(), 1.9673, 1e-12) << "p_WO(t_c).y";
  EXPECT_NEAR(wall.p_WO_c.z(), 1.71612, 1e-12) << "p_WO(t_c).z";
  // S for a wall facing -y_W: x_S = -x_W (left seen from the UAV), y_S = -y_W, z_S = z_W
  EXPECT_NEAR((wall.R_WS.col(0) - Eigen::Vector3d(-1, 0, 0)).norm(), 0.0, 1e-12) << "x_S";
  EXPECT_NEAR((wall.R_WS.col(1) - Eigen::Vector3d(0, -1, 0)).norm(), 0.0, 1e-12) << "y_S";
  EXPECT_NEAR((wall.R_WS.col(2) - Eigen::Vector3d(0, 0, 1)).norm(), 0.0, 1e-12) << "z_S";
}

struct WallCase {
  double wall_deg;  // scenario yaw of the wall (0 faces -y_W)
  double body_deg;  // body yaw offset from 180 deg at contact
};

void PrintTo(const WallCase& c, std::ostream* os) {
  *os << "wall " << c.wall_deg << " deg, body 180 + " << c.body_deg << " deg";
}

std::string CaseName(const ::testing::TestParamInfo<WallCase>& info) {
  auto part = [](double deg) {
    const long tenths = std::lround(deg * 10.0);
    return (tenths < 0 ? "M" : "") + std::to_string(std::labs(tenths) / 10) + "p" +
           std::to_string(std::labs(tenths) % 10);
  };
  return "Wall" + part(info.param.wall_deg) + "Body" + part(info.param.body_deg);
}

class MissionWallFrameCaseTest : public ::testing::TestWithParam<WallCase> {};

TEST_P(MissionWallFrameCaseTest, ReproducesTheWallFrameAndTheContactPoint) {
  const WallCase c = GetParam();
  const double yaw_S = kPi + c.wall_deg * kDegToRad;
  const double yaw_B = kPi + c.body_deg * kDegToRad;
  // the hinge lies flat on the wall: theta = yaw(S) - yaw(B) (paper sign), nonzero here
  const double theta = (c.wall_deg - c.body_deg) * kDegToRad;
  ASSERT_GT(std::abs(theta), 1.0 * kDegToRad);
  const Eigen::Vector3d p_WB(0.3, 1.4, 1.75);
  const double d = -0.0065;
  const WallFrameEstimate wall = EstimateWallFrame(EeGeometry{}, p_WB, Rz(yaw_B), d, theta);

  const Eigen::Matrix3d R_WS_expected = Rz(yaw_S);
  EXPECT_LT((wall.R_WS - R_WS_expected).norm(), 1e-12)
      << "R_WS for a wall at " << c.wall_deg << " deg, body at 180 + " << c.body_deg << " deg";
  EXPECT_NEAR(WrapAngle(wall.yaw_WS_rad - yaw_S), 0.0, 1e-12) << "yaw_WS";
  // eq 10 written out: p_WB + R_WB ((0, -0.429 - d, -0.067) + Rz(theta) p_EO)
  const Eigen::Vector3d p_EO(-0.02044, -0.0423, -0.01688);
  const Eigen::Vector3d expected =
      p_WB + Rz(yaw_B) * (Eigen::Vector3d(0.0, -0.429 - d, -0.067) + Rz(theta) * p_EO);
  EXPECT_LT((wall.p_WO_c - expected).norm(), 1e-12) << "p_WO(t_c) for a wall at " << c.wall_deg;
  // the wall normal y_S is the direction of the EE's y axis after the hinge
  EXPECT_LT((wall.R_WS.col(1) - (Rz(yaw_B) * Rz(theta)).col(1)).norm(), 1e-12) << "y_S = y_O";
}

INSTANTIATE_TEST_SUITE_P(Walls, MissionWallFrameCaseTest,
                         ::testing::Values(WallCase{0.0, 4.0}, WallCase{15.0, 0.0},
                                           WallCase{15.0, 3.0}, WallCase{-10.0, 0.0},
                                           WallCase{-10.0, -2.5}),
                         CaseName);

TEST(MissionWallFrameTest, UsesTheHeadingOfTheEeYAxisWhenTheBodyIsTilted) {
  // body yaw psi, pitched by alpha about x_B, hinge at theta: the y axis of R_WB Rz(theta) is
  // Rz(psi) (-sin theta, cos theta cos alpha, cos theta sin alpha), whose heading (eq 9) is
  // psi + atan2(sin theta, cos theta cos alpha) = psi + 15.22 deg for theta = 15, alpha = 10 deg
  // (the x axis would give psi + atan2(sin theta cos alpha, cos theta) = psi + 14.78 deg)
  const double psi = kPi + 2.0 * kDegToRad;
  const double alpha = 10.0 * kDegToRad;
  const double theta = 15.0 * kDegToRad;
  const WallFrameEstimate wall =
      EstimateWallFrame(EeGeometry{}, Eigen::Vector3d::Zero(), Rz(psi) * Rx(alpha), -0.003, theta);
  const double expected = psi + std::atan2(std::sin(theta), std::cos(theta) * std::cos(alpha));
  EXPECT_NEAR(WrapAngle(wall.yaw_WS_rad - expected), 0.0, 1e-12)
      << "wall yaw from the heading of y_O under body tilt";
  EXPECT_GT(std::abs(WrapAngle(wall.yaw_WS_rad - (psi + 14.78 * kDegToRad))), 0.4 * kDegToRad)
      << "wall yaw taken from the x axis";
}

TEST(MissionWallFrameTest, YawOfYAxisIsTheYawOfAPureRotation) {
  for (double a : {-3.0, -1.2, 0.0, 0.7, 3.1}) {
    EXPECT_NEAR(YawOfYAxis(Rz(a)), a, 1e-12) << "yaw of the y axis of Rz(" << a << ")";
  }
}

}  // namespace
}  // namespace tacsim::control
