// Integration: slip severity = share of the ball's rolling lost against pure rolling, measured on
// the kinematic-driver rig (slip_rig.h) over wall angles, path speeds, horizontal and vertical
// paths in both directions, the sine and the spring's normal-force range. The rig turns with the
// wall, so the body is yawed a quarter of the wall angle off the wall normal (the passive hinge
// takes it, as it does in flight) to make the angle matter. One flight per cell
// runs consecutive 1 s windows of severity 0, 0.3, 0.7 and 1; every window must lose its severity
// within 5 points, and the second ball (X13) must keep rolling. The wider grid is
// scripts/slip-grid (the same rig, more cells; docs/faults.md has its numbers).
#include <gtest/gtest.h>

#include <cstdio>
#include <string>

#include "slip_rig.h"

namespace tacsim::sim {
namespace {

using testing::SlipPath;

struct GridCell {
  double wall_yaw_deg;
  double speed_mps;
  SlipPath path;
  double direction;
  double press_m;
  std::string bearing_model;  ///< end_effector.ball_bearing_model
};

constexpr double kSeverities[] = {0.0, 0.3, 0.7, 1.0};
constexpr double kWindowS = 1.0;                                     // 5 traction-loss periods
constexpr double kFirstWindowS = testing::kSlipRigPathStartS + 0.5;  // after the speed ramp

const char* PathName(SlipPath path) {
  switch (path) {
    case SlipPath::kHorizontal:
      return "horizontal";
    case SlipPath::kVertical:
      return "vertical";
    case SlipPath::kSine:
      return "sine";
  }
  return "?";
}

testing::SlipRigCase MakeCase(const GridCell& cell, const std::string& ball) {
  testing::SlipRigCase c;
  c.wall_yaw_deg = cell.wall_yaw_deg;
  c.speed_mps = cell.speed_mps;
  c.path = cell.path;
  c.direction = cell.direction;
  c.press_m = cell.press_m;
  c.bearing_model = cell.bearing_model;
  c.body_yaw_offset_deg = 0.25 * cell.wall_yaw_deg;
  for (size_t k = 0; k < std::size(kSeverities); ++k) {
    const double t0 = kFirstWindowS + k * kWindowS;
    faults::FaultSpec slip;
    slip.type = "slip";
    slip.start_s = t0;
    slip.end_s = t0 + kWindowS;
    slip.severity = kSeverities[k];
    slip.ball = ball;
    c.faults.push_back(slip);
    c.windows.push_back({t0, t0 + kWindowS});
  }
  return c;
}

double EndS() { return kFirstWindowS + std::size(kSeverities) * kWindowS; }

class SlipGrid : public ::testing::TestWithParam<GridCell> {};

TEST_P(SlipGrid, EveryWindowLosesItsSeverityAndTheSecondBallKeepsRolling) {
  const GridCell& cell = GetParam();
  const testing::SlipRigResult r = testing::RunSlipRig(MakeCase(cell, "x19"), EndS());
  ASSERT_TRUE(r.ok) << "the rig flight diverged";
  // traction returning at speed can kick a ball off for a tick or two: a real but small effect
  EXPECT_GT(r.contact_share[0], 0.98) << "x19 share of the path ticks in contact";
  EXPECT_GT(r.contact_share[1], 0.98) << "x13 share of the path ticks in contact";
  EXPECT_LT(r.max_plate_yaw_deg, 1.0) << "plate-to-wall yaw: slip must not turn the plate";
  for (size_t k = 0; k < std::size(kSeverities); ++k) {
    const testing::BallShares& w = r.windows[k];
    std::printf(
        "slip grid (%s): wall %+5.1f deg %-10s dir %+.0f speed %.2f m/s press %.1f mm N %.2f N"
        " | severity %.2f: x19 lost %.4f x13 lost %.4f (true %.3f m, contact %.3f %.3f)\n",
        cell.bearing_model.c_str(), cell.wall_yaw_deg, PathName(cell.path), cell.direction,
        cell.speed_mps, 1e3 * cell.press_m, w.mean_normal_n, kSeverities[k], w.lost[0], w.lost[1],
        w.true_m[0], r.contact_share[0], r.contact_share[1]);
    EXPECT_NEAR(w.lost[0], kSeverities[k], kSeverities[k] == 0.0 ? 0.005 : 0.05)
        << "x19 share of rolling lost at severity " << kSeverities[k];
    EXPECT_LT(std::abs(w.lost[1]), 0.01) << "x13 share of rolling lost while only x19 slips";
  }
}

std::vector<GridCell> Cells(const std::string& bearing_model) {
  std::vector<GridCell> cells;
  for (double angle : {-40.0, 0.0, 40.0}) {
    for (double speed : {0.03, 0.1, 0.5}) {
      for (SlipPath path : {SlipPath::kHorizontal, SlipPath::kVertical}) {
        cells.push_back({angle, speed, path, 1.0, 0.003, ""});
      }
    }
    cells.push_back({angle, 0.1, SlipPath::kSine, 1.0, 0.003, ""});
  }
  // the other direction, and the spring's normal-force range (k = 500 N/m: 1 N and 4 N)
  cells.push_back({0.0, 0.1, SlipPath::kHorizontal, -1.0, 0.003, ""});
  cells.push_back({0.0, 0.1, SlipPath::kVertical, -1.0, 0.003, ""});
  cells.push_back({15.0, 0.3, SlipPath::kSine, -1.0, 0.003, ""});
  cells.push_back({0.0, 0.1, SlipPath::kHorizontal, 1.0, 0.002, ""});
  cells.push_back({0.0, 0.1, SlipPath::kHorizontal, 1.0, 0.008, ""});
  for (GridCell& cell : cells) cell.bearing_model = bearing_model;
  return cells;
}

std::string CellName(const ::testing::TestParamInfo<GridCell>& info) {
  const GridCell& c = info.param;
  char name[96];
  std::snprintf(name, sizeof(name), "wall%s%02d_%s%s_%03dmmps_press%02d",
                c.wall_yaw_deg < 0 ? "m" : "p", static_cast<int>(std::abs(c.wall_yaw_deg)),
                PathName(c.path), c.direction < 0 ? "_back" : "",
                static_cast<int>(std::lround(1000 * c.speed_mps)),
                static_cast<int>(std::lround(10000 * c.press_m)));
  return name;
}

INSTANTIATE_TEST_SUITE_P(Envelope, SlipGrid, ::testing::ValuesIn(Cells("per_dof")), CellName);
// the same cells with the bearing's friction opposite the ball's rotation: a slip fault means its
// severity whichever bearing model the ball turns in
INSTANTIATE_TEST_SUITE_P(IsotropicBearing, SlipGrid, ::testing::ValuesIn(Cells("isotropic")),
                         CellName);

TEST(SlipBalls, EachBallSlipsAloneOrTogether) {
  const GridCell cell{0.0, 0.1, SlipPath::kHorizontal, 1.0, 0.003, "per_dof"};
  for (const char* ball : {"x13", "both"}) {
    const testing::SlipRigResult r = testing::RunSlipRig(MakeCase(cell, ball), EndS());
    ASSERT_TRUE(r.ok) << ball;
    EXPECT_GT(r.contact_share[0], 0.98) << "x19 share of the path ticks in contact, " << ball;
    EXPECT_GT(r.contact_share[1], 0.98) << "x13 share of the path ticks in contact, " << ball;
    const bool x19_slips = std::string(ball) == "both";
    for (size_t k = 0; k < std::size(kSeverities); ++k) {
      const testing::BallShares& w = r.windows[k];
      std::printf("slip ball %s severity %.2f: x19 lost %.4f x13 lost %.4f\n", ball, kSeverities[k],
                  w.lost[0], w.lost[1]);
      EXPECT_NEAR(w.lost[1], kSeverities[k], 0.05) << "x13 share of rolling lost, ball " << ball;
      EXPECT_NEAR(w.lost[0], x19_slips ? kSeverities[k] : 0.0, x19_slips ? 0.05 : 0.01)
          << "x19 share of rolling lost, ball " << ball;
    }
  }
}

// Natural slip, no fault: the ball slides once the wall's friction cannot turn it against its
// bearing, mu N r below the bearing friction torque (1e-4 N m; at r = 9.5 mm mu N ~ 0.011 N).
// Measured (DISABLED_OnsetSweep): > 50 % lost below mu N ~ 0.012 N, < 1 % above ~ 0.02 N at
// 0.1 m/s (~ 0.03 N at 0.5 m/s).
testing::SlipRigResult NaturalSlide(double wall_friction, double press_m, double speed_mps,
                                    const std::string& bearing_model = "per_dof") {
  testing::SlipRigCase c;
  c.bearing_model = bearing_model;
  c.wall_friction = wall_friction;
  c.press_m = press_m;
  c.speed_mps = speed_mps;
  c.windows.push_back({kFirstWindowS, kFirstWindowS + 2 * kWindowS});
  const testing::SlipRigResult r = testing::RunSlipRig(c, kFirstWindowS + 2 * kWindowS);
  EXPECT_TRUE(r.ok) << "rig flight, mu " << wall_friction << " press " << press_m;
  return r;
}

double NaturalLost(double wall_friction, double press_m, double speed_mps) {
  return NaturalSlide(wall_friction, press_m, speed_mps).windows[0].lost[0];
}

TEST(NaturalSlip, StartsWhereFrictionTimesNormalForceFallsBelowTheBearingTorque) {
  // press 3 mm: N ~ 0.72 N on the sensing ball
  const double rolls = NaturalLost(0.03, 0.003, 0.1);   // mu N ~ 0.022 N
  const double slides = NaturalLost(0.01, 0.003, 0.1);  // mu N ~ 0.007 N
  std::printf("natural slip: mu 0.03 lost %.4f, mu 0.01 lost %.4f\n", rolls, slides);
  EXPECT_LT(rolls, 0.01) << "share of rolling lost above the onset (mu N = 0.022 N)";
  EXPECT_GT(slides, 0.5) << "share of rolling lost below the onset (mu N = 0.007 N)";
}

// With end_effector.ball_bearing_model: isotropic the onset is where the documentation puts it:
// the ball slides once mu N r falls below the bearing's friction torque f. Measured with the
// press's own normal force (0.72 N): 92 % of the rolling lost at 0.9 f, 3-8 % at 1.1-1.5 f (the
// ball sticks and slips), none from 1.7 f; the per_dof model reads the same on this rig (77 %,
// 2-8 %, none), its difference shows in flight (docs/faults.md).
TEST(NaturalSlip, IsotropicBearingSlidesBelowMuNrEqualsF) {
  const double f_nm = EndEffectorParams().ball_bearing_friction_nm;
  const double r_m = 0.5 * ModelSpec().sensing_ball_diameter_m;
  const double press_m = 0.003;
  // the normal force of this press, measured on a rolling flight
  const double normal_n = NaturalSlide(0.8, press_m, 0.1, "isotropic").windows[0].mean_normal_n;
  ASSERT_GT(normal_n, 0.1) << "sensing ball normal force [N]";
  const double onset_mu = f_nm / (r_m * normal_n);
  const double below = NaturalSlide(0.9 * onset_mu, press_m, 0.1, "isotropic").windows[0].lost[0];
  const double above = NaturalSlide(1.7 * onset_mu, press_m, 0.1, "isotropic").windows[0].lost[0];
  std::printf("isotropic bearing: N %.3f N, onset mu %.4f; lost %.4f at 0.9 f, %.4f at 1.7 f\n",
              normal_n, onset_mu, below, above);
  EXPECT_GT(below, 0.5) << "share of rolling lost at mu N r = 0.9 f";
  EXPECT_LT(above, 0.01) << "share of rolling lost at mu N r = 1.7 f";
}

// the measured sweep of docs/faults.md (scripts/slip-grid runs it)
TEST(NaturalSlip, DISABLED_OnsetSweep) {
  for (double press_m : {0.0015, 0.003, 0.006, 0.012}) {
    for (double mu : {0.005, 0.008, 0.01, 0.012, 0.015, 0.02, 0.03, 0.05}) {
      for (double speed : {0.03, 0.1, 0.5}) {
        const testing::SlipRigResult r = NaturalSlide(mu, press_m, speed);
        std::printf(
            "natural slip: press %.1f mm N %.3f N mu %.3f mu*N %.4f N speed %.2f m/s: "
            "x19 lost %.4f x13 lost %.4f\n",
            1e3 * press_m, r.windows[0].mean_normal_n, mu, mu * r.windows[0].mean_normal_n, speed,
            r.windows[0].lost[0], r.windows[0].lost[1]);
        std::fflush(stdout);
      }
    }
  }
}

}  // namespace
}  // namespace tacsim::sim
