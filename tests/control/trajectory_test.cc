#include "control/trajectory.h"

#include <gtest/gtest.h>

#include <cmath>
#include <stdexcept>

#include "control/mission_rules.h"
#include "core/rotation.h"

namespace tacsim::control {
namespace {

constexpr double kTol = 1e-12;

TrajectoryParams Params(const char* type) {
  TrajectoryParams p;
  p.type = type;
  p.speed_mps = 0.1;
  p.length_m = 1.0;
  p.direction_deg = 0.0;
  p.amplitude_m = 0.2;
  p.wavelength_m = 1.0;
  p.radius_m = 0.25;
  p.height_m = 0.5;
  return p;
}

void ExpectNear(const Eigen::Vector3d& actual, const Eigen::Vector3d& expected, double tol,
                const char* what) {
  EXPECT_LT((actual - expected).norm(), tol)
      << what << ": got (" << actual.transpose() << "), expected (" << expected.transpose() << ")";
}

TEST(TrajectoryTest, EveryTypeStartsAtTheContactPointAndStaysInTheWallPlane) {
  for (const char* type : {"line", "sine", "circle", "rectangle"}) {
    const WallTrajectory trajectory(Params(type));
    ExpectNear(trajectory.Position(0.0), Eigen::Vector3d::Zero(), kTol, type);
    ExpectNear(trajectory.Position(-1.0), Eigen::Vector3d::Zero(), kTol, type);
    EXPECT_EQ(trajectory.Velocity(-1.0).norm(), 0.0) << type << ": velocity before the start";
    for (double t = 0.0; t < trajectory.duration_s() + 2.0; t += 0.05) {
      EXPECT_EQ(trajectory.Position(t).y(), 0.0) << type << ": p_SO_des.y (wall normal) at " << t;
    }
  }
}

TEST(TrajectoryTest, LineHasLengthSpeedDirectionAndFinish) {
  const WallTrajectory line(Params("line"));
  // 1 m at 0.1 m/s = 10 s
  EXPECT_NEAR(line.duration_s(), 10.0, kTol) << "line duration";
  EXPECT_NEAR(line.path_length_m(), 1.0, kTol) << "line length";
  ExpectNear(line.Position(5.0), {0.5, 0.0, 0.0}, kTol, "line position at 5 s (along +x_S)");
  ExpectNear(line.Velocity(5.0), {0.1, 0.0, 0.0}, kTol, "line velocity");
  EXPECT_FALSE(line.Finished(9.95)) << "line finished before 10 s";
  EXPECT_TRUE(line.Finished(10.0)) << "line not finished at 10 s";
  ExpectNear(line.Position(25.0), {1.0, 0.0, 0.0}, kTol, "line end point held");
  ExpectNear(line.Velocity(25.0), Eigen::Vector3d::Zero(), kTol, "line velocity after the end");
  EXPECT_TRUE(line.Sample(10.0).finished) << "sample.finished at the end";

  TrajectoryParams up = Params("line");
  up.direction_deg = 90.0;
  ExpectNear(WallTrajectory(up).Position(2.0), {0.0, 0.0, 0.2}, kTol, "line at 90 deg goes up");

  TrajectoryParams slanted = Params("line");
  slanted.direction_deg = 30.0;
  const WallTrajectory slanted_line(slanted);
  // 0.3 m at 30 deg: (0.3 cos 30, 0, 0.3 sin 30) = (0.259808, 0, 0.15)
  ExpectNear(slanted_line.Position(3.0), {0.2598076211353316, 0.0, 0.15}, 1e-12,
             "line at 30 deg after 3 s");
  EXPECT_NEAR(slanted_line.Velocity(3.0).norm(), 0.1, kTol) << "line speed at 30 deg";
}

TEST(TrajectoryTest, SineKeepsTheLateralSpeedAndHasAmplitudeAndWavelength) {
  const WallTrajectory sine(Params("sine"));
  EXPECT_NEAR(sine.duration_s(), 10.0, kTol) << "sine duration = length / lateral speed";
  // quarter wavelength at x = 0.25 m (t = 2.5 s): crest z = +0.2
  ExpectNear(sine.Position(2.5), {0.25, 0.0, 0.2}, 1e-12, "sine crest");
  ExpectNear(sine.Position(7.5), {0.75, 0.0, -0.2}, 1e-12, "sine trough");
  ExpectNear(sine.Position(5.0), {0.5, 0.0, 0.0}, 1e-12, "sine half wavelength");
  for (double t = 0.0; t < 10.0; t += 0.37) {
    EXPECT_NEAR(sine.Velocity(t).x(), 0.1, kTol) << "sine lateral speed at " << t;
  }
  // dz/dt at the start = a (2 pi / w) v = 0.2 * 2 pi * 0.1
  EXPECT_NEAR(sine.Velocity(0.0).z(), 0.2 * 2.0 * kPi * 0.1, 1e-12) << "sine vertical speed";
  EXPECT_TRUE(sine.Finished(10.0)) << "sine finished at x = length";
  ExpectNear(sine.Position(11.0), {1.0, 0.0, 0.0}, 1e-12, "sine end point");
  // arc length by summing 200000 chords
  double chords = 0.0;
  Eigen::Vector3d last = sine.Position(0.0);
  for (int i = 1; i <= 200000; ++i) {
    const Eigen::Vector3d next = sine.Position(10.0 * i / 200000.0);
    chords += (next - last).norm();
    last = next;
  }
  EXPECT_NEAR(sine.path_length_m(), chords, 1e-6) << "sine path length";
}

TEST(TrajectoryTest, CircleRunsOneTurnAtConstantSpeedFromTheTop) {
  const WallTrajectory circle(Params("circle"));
  const double duration = 2.0 * kPi * 0.25 / 0.1;  // 15.70796 s
  EXPECT_NEAR(circle.duration_s(), duration, 1e-12) << "circle duration";
  EXPECT_NEAR(circle.path_length_m(), 2.0 * kPi * 0.25, 1e-12) << "circle length";
  const Eigen::Vector3d center(0.0, 0.0, -0.25);
  ExpectNear(circle.Position(duration / 4), {0.25, 0.0, -0.25}, 1e-12, "circle quarter turn");
  ExpectNear(circle.Position(duration / 2), {0.0, 0.0, -0.5}, 1e-12, "circle half turn");
  ExpectNear(circle.Position(3 * duration / 4), {-0.25, 0.0, -0.25}, 1e-12,
             "circle three quarters");
  for (double t = 0.0; t < duration; t += 0.41) {
    EXPECT_NEAR((circle.Position(t) - center).norm(), 0.25, 1e-12) << "circle radius at " << t;
    EXPECT_NEAR(circle.Velocity(t).norm(), 0.1, 1e-12) << "circle speed at " << t;
  }
  EXPECT_FALSE(circle.Finished(duration - 0.01)) << "circle finished early";
  EXPECT_TRUE(circle.Finished(duration)) << "circle not finished after one turn";
  ExpectNear(circle.Position(duration + 1.0), Eigen::Vector3d::Zero(), 1e-15,
             "circle back at the contact point");
}

TEST(TrajectoryTest, RectangleVisitsItsCornersAtConstantSpeed) {
  const WallTrajectory rectangle(Params("rectangle"));
  // perimeter 2 (1 + 0.5) = 3 m at 0.1 m/s = 30 s
  EXPECT_NEAR(rectangle.duration_s(), 30.0, kTol) << "rectangle duration";
  EXPECT_NEAR(rectangle.path_length_m(), 3.0, kTol) << "rectangle perimeter";
  ExpectNear(rectangle.Position(5.0), {0.5, 0.0, 0.0}, 1e-12, "rectangle edge 1 (+x)");
  ExpectNear(rectangle.Position(10.0), {1.0, 0.0, 0.0}, 1e-12, "rectangle corner 2");
  ExpectNear(rectangle.Position(12.5), {1.0, 0.0, -0.25}, 1e-12, "rectangle edge 2 (down)");
  ExpectNear(rectangle.Position(15.0), {1.0, 0.0, -0.5}, 1e-12, "rectangle corner 3");
  ExpectNear(rectangle.Position(20.0), {0.5, 0.0, -0.5}, 1e-12, "rectangle edge 3 (-x)");
  ExpectNear(rectangle.Position(27.5), {0.0, 0.0, -0.25}, 1e-12, "rectangle edge 4 (up)");
  ExpectNear(rectangle.Velocity(5.0), {0.1, 0.0, 0.0}, kTol, "rectangle velocity edge 1");
  ExpectNear(rectangle.Velocity(12.5), {0.0, 0.0, -0.1}, kTol, "rectangle velocity edge 2");
  ExpectNear(rectangle.Velocity(20.0), {-0.1, 0.0, 0.0}, kTol, "rectangle velocity edge 3");
  ExpectNear(rectangle.Velocity(27.5), {0.0, 0.0, 0.1}, kTol, "rectangle velocity edge 4");
  EXPECT_FALSE(rectangle.Finished(29.95)) << "rectangle finished early";
  EXPECT_TRUE(rectangle.Finished(30.0)) << "rectangle not finished";
  ExpectNear(rectangle.Position(31.0), Eigen::Vector3d::Zero(), 1e-15, "rectangle closes");
}

TEST(TrajectoryTest, ParsesTypeNamesAndRejectsBadParameters) {
  EXPECT_EQ(ParseTrajectoryType("circle"), TrajectoryType::kCircle);
  EXPECT_FALSE(ParseTrajectoryType("spiral").has_value()) << "unknown type parsed";
  EXPECT_STREQ(ToString(TrajectoryType::kRectangle), "rectangle");
  TrajectoryParams spiral = Params("spiral");
  EXPECT_THROW(WallTrajectory{spiral}, std::invalid_argument);
  TrajectoryParams stopped = Params("line");
  stopped.speed_mps = 0.0;
  EXPECT_THROW(WallTrajectory{stopped}, std::invalid_argument);
  EXPECT_NE(CheckTrajectoryParams(stopped).find("mission.trajectory.speed_mps"), std::string::npos)
      << "message names the key: " << CheckTrajectoryParams(stopped);
}

}  // namespace
}  // namespace tacsim::control
