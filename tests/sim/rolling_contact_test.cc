// Integration: with the body welded to a kinematic driver (no flight controller), the
// end-effector pressed on walls at several angles slides 0.5 m; the sensing ball rolls without
// slip (its rotation relative to the plate accounts for the plate's travel over the wall) and the
// passive revolute joint aligns the plate with the wall.
#include <gtest/gtest.h>

#include <cmath>

#include "core/kinematics.h"
#include "core/rotation.h"
#include "flight_rig.h"

namespace tacsim::sim {
namespace {

struct SlideResult {
  double rolled_m = 0.0;    // |sum of ball-rotation travel|, from the joint rotation
  double true_m = 0.0;      // |sum of plate travel over the wall at the TCP|
  double mismatch_m = 0.0;  // |difference of the two displacement vectors|
  double max_align_error_deg = 0.0;
  double mean_d_m = 0.0;
  bool in_contact_throughout = true;
};

// Drives the body along the wall with a weld and integrates both displacements.
SlideResult SlideAlongWall(double wall_yaw_deg, double body_yaw_offset_deg) {
  ModelSpec spec = testing::DefaultSpec();
  spec.wall.yaw_deg = wall_yaw_deg;
  spec.wall.position_m = {0.0, 2.0};
  VehiclePlant plant(spec);
  plant.SetDriverWeld(true);

  const double wall_yaw_rad = wall_yaw_deg * kDegToRad;
  const Eigen::Matrix3d R_WS = Rz(kPi + wall_yaw_rad);
  const Eigen::Vector3d n_W = R_WS.col(1);  // outward normal
  const Eigen::Vector3d p_W_surface(0.0, 2.0, 1.5);
  const double body_yaw_rad = kPi + wall_yaw_rad + body_yaw_offset_deg * kDegToRad;
  const Eigen::Matrix3d R_WB = Rz(body_yaw_rad);
  const Eigen::Quaterniond q_WB(R_WB);
  const double press_m = 0.003;
  const double tcp_depth_m = -spec.geometry.p_EO_m.y();
  // body position for a pivot at distance tcp_depth + gap from the surface, with d = -press
  auto body_position = [&](double gap_m, const Eigen::Vector3d& along_S) {
    const Eigen::Vector3d p_WE = p_W_surface + R_WS * along_S + n_W * (tcp_depth_m + gap_m);
    return Eigen::Vector3d(p_WE - R_WB * PivotInBody(spec.geometry, -press_m));
  };
  const double g_n = plant.world().VehicleMass() * 9.81;
  const double r = 0.0095;
  const double dt_s = 1.0 / spec.physics.rate_hz;
  const std::array<double, 4> motors_off{0, 0, 0, 0};

  SlideResult result;
  Eigen::Vector3d rolled_W = Eigen::Vector3d::Zero();
  Eigen::Vector3d true_W = Eigen::Vector3d::Zero();
  Eigen::Quaterniond q_prev = Eigen::Quaterniond::Identity();
  const Eigen::Vector3d direction_S(std::cos(20 * kDegToRad), 0, std::sin(20 * kDegToRad));
  const double approach_s = 1.5, settle_s = 1.0, slide_s = 5.0, speed_mps = 0.1;
  const Tick total = static_cast<Tick>((approach_s + settle_s + slide_s) * spec.physics.rate_hz);
  double d_sum = 0.0;
  int d_count = 0;
  plant.SetBodyPose(body_position(0.02, Eigen::Vector3d::Zero()), q_WB);
  for (Tick tick = 0; tick < total; ++tick) {
    const double t_s = tick * dt_s;
    Eigen::Vector3d p_WB_driver;
    if (t_s < approach_s) {
      // from 2 cm off the wall to -press compression
      const double gap_m = 0.02 * (1.0 - std::min(1.0, t_s / (approach_s - 0.3)));
      p_WB_driver = body_position(gap_m, Eigen::Vector3d::Zero());
    } else if (t_s < approach_s + settle_s) {
      p_WB_driver = body_position(0.0, Eigen::Vector3d::Zero());
    } else {
      const double s_m = speed_mps * (t_s - approach_s - settle_s);
      p_WB_driver = body_position(0.0, direction_S * s_m);
    }
    // the weld pulls the body onto the driver pose; gravity is compensated so it does not sag
    plant.SetDriverPose(p_WB_driver, q_WB);
    plant.SetBodyForce(Eigen::Vector3d(0, 0, g_n));
    EXPECT_TRUE(plant.BeginTick(tick)) << plant.divergence().reason;
    const Truth& truth = plant.truth();
    const Eigen::Quaterniond q_PBall = truth.ball[0].q_PBall;
    if (t_s >= approach_s + settle_s) {
      // ball rotation relative to the plate over the step, as a rotation vector in P
      const Eigen::AngleAxisd delta(q_PBall * q_prev.conjugate());
      const Eigen::Vector3d dtheta_P = delta.angle() * delta.axis();
      const Eigen::Vector3d travel_P = dtheta_P.cross(Eigen::Vector3d(0, r, 0));
      rolled_W += truth.q_WP * travel_P;
      // the plate's motion over the wall at the TCP, in the wall plane
      const Eigen::Vector3d v_W = truth.v_WO_W - n_W * n_W.dot(truth.v_WO_W);
      true_W += v_W * dt_s;
      result.in_contact_throughout =
          result.in_contact_throughout && truth.ball[0].in_contact && truth.ball[1].in_contact;
      const Eigen::Vector3d y_P_W = truth.q_WP * Eigen::Vector3d::UnitY();
      const double align_deg = std::atan2(y_P_W.cross(n_W).z(), y_P_W.dot(n_W)) * kRadToDeg;
      result.max_align_error_deg = std::max(result.max_align_error_deg, std::abs(align_deg));
      d_sum += truth.d_m;
      ++d_count;
    }
    q_prev = q_PBall;
    EXPECT_TRUE(plant.EndTick(motors_off));
  }
  result.rolled_m = rolled_W.norm();
  result.true_m = true_W.norm();
  result.mismatch_m = (rolled_W - true_W).norm();
  result.mean_d_m = d_count > 0 ? d_sum / d_count : 0.0;
  return result;
}

class RollingContact : public ::testing::TestWithParam<double> {};

TEST_P(RollingContact, BallRollsWithoutSlipAndPlateAligns) {
  const double wall_yaw_deg = GetParam();
  const SlideResult result = SlideAlongWall(wall_yaw_deg, 6.0);
  EXPECT_TRUE(result.in_contact_throughout) << "both balls in contact during the slide";
  EXPECT_NEAR(result.true_m, 0.5, 0.02)
      << "true slide length on the " << wall_yaw_deg << " deg wall";
  EXPECT_LT(result.mismatch_m / result.true_m, 0.001)
      << "ball rolling vs true contact displacement on the " << wall_yaw_deg << " deg wall: rolled "
      << result.rolled_m << " m, true " << result.true_m << " m";
  EXPECT_LT(result.max_align_error_deg, 0.5)
      << "plate-to-wall alignment by the passive joint on the " << wall_yaw_deg << " deg wall";
  EXPECT_LT(result.mean_d_m, -0.001) << "the spring is compressed (d < 0)";
}

INSTANTIATE_TEST_SUITE_P(Walls, RollingContact, ::testing::Values(0.0, 15.0, -10.0, 30.0));

}  // namespace
}  // namespace tacsim::sim
