#pragma once
// Test rig for slip: the body welded to a kinematic driver (no flight controller) presses the
// end-effector on a wall and slides it along a path, while a FaultInjector and FaultPhysics apply
// slip windows exactly as Simulation does. Per window and ball it measures the share of the
// ball's rolling lost against pure rolling from the contact truth:
//   rolled = r (w_Ball_W x n_W)   surface travel the ball's rotation accounts for
//   true   = contact-point travel over the wall (the ball centre's tangential motion)
//   lost   = 1 - sum |rolled| / sum |true|, summed over 10 ms chunks.

#include <algorithm>
#include <array>
#include <cmath>
#include <string>
#include <vector>

#include "core/kinematics.h"
#include "core/rotation.h"
#include "faults/fault_injector.h"
#include "scenario/model_params.h"
#include "sim/fault_physics.h"
#include "sim/vehicle_plant.h"

namespace tacsim::sim::testing {

enum class SlipPath { kHorizontal, kVertical, kSine };

struct SlipRigCase {
  double wall_yaw_deg = 0.0;
  double speed_mps = 0.1;  ///< along the path (sine: along x_S)
  SlipPath path = SlipPath::kHorizontal;
  double direction = 1.0;            ///< +1 / -1: along +x_S (+z_S) or back
  double press_m = 0.003;            ///< spring compression held by the driver (N = k press)
  double body_yaw_offset_deg = 0.0;  ///< body yaw against the wall normal (the hinge takes it)
  double wall_friction = 0.8;
  /// end_effector.ball_bearing_model (the simulation's default unless a case says otherwise)
  std::string bearing_model = sim::EndEffectorParams().ball_bearing_model;
  std::vector<faults::FaultSpec> faults;       ///< anchor run; windows after kSlipRigPathStartS
  std::vector<std::array<double, 2>> windows;  ///< measured [t0, t1) [s]
};

constexpr double kSlipRigPathStartS = 2.5;  // approach 1.5 s, settle 1 s
constexpr double kSlipRigRampS = 0.3;       // the driver reaches its speed smoothly

struct BallShares {
  double lost[2] = {0, 0};    ///< per ball, share of rolling lost
  double true_m[2] = {0, 0};  ///< per ball, contact-point travel
  double mean_normal_n = 0;   ///< sensing ball
};

struct SlipRigResult {
  std::vector<BallShares> windows;
  double contact_share[2] = {0, 0};  ///< per ball, share of the path ticks in contact
  bool ok = true;
  double max_plate_yaw_deg = 0.0;  ///< plate-to-wall misalignment during the path
};

inline SlipRigResult RunSlipRig(const SlipRigCase& c, double end_s) {
  ModelSpec spec;
  spec.wall.yaw_deg = c.wall_yaw_deg;
  spec.wall.position_m = {0.0, 2.0};
  spec.wall.friction = c.wall_friction;
  spec.end_effector.ball_bearing_model = c.bearing_model;
  VehiclePlant plant(spec);
  plant.SetDriverWeld(true);
  MujocoWorld& world = plant.world();
  FaultPhysics fault_physics(&world);
  faults::FaultInjector injector(c.faults, spec.physics.rate_hz, 1);

  const Eigen::Matrix3d R_WS = Rz(kPi + c.wall_yaw_deg * kDegToRad);
  const Eigen::Vector3d n_W = R_WS.col(1);  // away from the wall
  const double p_z0 = c.path == SlipPath::kVertical && c.direction < 0 ? 3.0 : 1.2;
  const Eigen::Vector3d p_W_surface(0.0, 2.0, p_z0);
  const Eigen::Matrix3d R_WB = Rz(kPi + (c.wall_yaw_deg + c.body_yaw_offset_deg) * kDegToRad);
  const Eigen::Quaterniond q_WB(R_WB);
  const double tcp_depth_m = -spec.geometry.p_EO_m.y();
  const auto body_position = [&](double gap_m, const Eigen::Vector3d& p_S) {
    const Eigen::Vector3d p_WE = p_W_surface + R_WS * p_S + n_W * (tcp_depth_m + gap_m);
    return Eigen::Vector3d(p_WE - R_WB * PivotInBody(spec.geometry, -c.press_m));
  };
  // path position in S after `t_s` of motion (smooth start, then constant speed)
  const auto path_S = [&](double t_s) {
    const double s = c.speed_mps * (t_s < kSlipRigRampS ? 0.5 * t_s * t_s / kSlipRigRampS
                                                        : t_s - 0.5 * kSlipRigRampS);
    switch (c.path) {
      case SlipPath::kHorizontal:
        return Eigen::Vector3d(c.direction * s, 0, 0);
      case SlipPath::kVertical:
        return Eigen::Vector3d(0, 0, c.direction * s);
      case SlipPath::kSine:
        return Eigen::Vector3d(c.direction * s, 0, 0.2 * std::sin(2 * kPi * s / 1.0));
    }
    return Eigen::Vector3d::Zero().eval();
  };
  const mjModel* m = world.model();
  const double radius_m[2] = {m->geom_size[3 * world.ids().ball_geom[0]],
                              m->geom_size[3 * world.ids().ball_geom[1]]};
  const double g_n = world.VehicleMass() * 9.81;
  const double dt_s = 1.0 / spec.physics.rate_hz;
  const std::array<double, 4> motors_off{0, 0, 0, 0};

  SlipRigResult result;
  result.windows.resize(c.windows.size());
  struct Accumulator {
    Eigen::Vector3d rolled_W[2], true_W[2];
    double rolled_sum[2] = {0, 0}, true_sum[2] = {0, 0};
    double normal_sum = 0;
    int ticks = 0;
  };
  std::vector<Accumulator> acc(c.windows.size());
  for (Accumulator& a : acc) {
    for (int i = 0; i < 2; ++i) a.rolled_W[i] = a.true_W[i] = Eigen::Vector3d::Zero();
  }
  Eigen::Vector3d p_WC_prev[2];
  bool have_prev = false;
  int path_ticks = 0;
  const Tick total = static_cast<Tick>(std::llround(end_s * spec.physics.rate_hz));
  plant.SetBodyPose(body_position(0.02, Eigen::Vector3d::Zero()), q_WB);
  for (Tick tick = 0; tick < total; ++tick) {
    const double t_s = tick * dt_s;
    const double approach_s = 1.5;
    Eigen::Vector3d p_WB_driver;
    if (t_s < approach_s) {
      const double gap_m = 0.02 * (1.0 - std::min(1.0, t_s / (approach_s - 0.3)));
      p_WB_driver = body_position(gap_m, Eigen::Vector3d::Zero());
    } else if (t_s < kSlipRigPathStartS) {
      p_WB_driver = body_position(0.0, Eigen::Vector3d::Zero());
    } else {
      p_WB_driver = body_position(0.0, path_S(t_s - kSlipRigPathStartS));
    }
    plant.SetDriverPose(p_WB_driver, q_WB);
    plant.SetBodyForce(Eigen::Vector3d(0, 0, g_n));
    injector.Update(tick, {});
    fault_physics.Apply(injector.physics_faults(), n_W);
    if (!plant.BeginTick(tick)) {
      result.ok = false;
      return result;
    }
    const Truth& truth = plant.truth();
    if (t_s >= kSlipRigPathStartS) {
      for (int i = 0; i < 2; ++i) result.contact_share[i] += truth.ball[i].in_contact ? 1 : 0;
      ++path_ticks;
      const Eigen::Vector3d y_P_W = truth.q_WP * Eigen::Vector3d::UnitY();
      result.max_plate_yaw_deg =
          std::max(result.max_plate_yaw_deg,
                   std::abs(std::atan2(y_P_W.cross(n_W).z(), y_P_W.dot(n_W)) * kRadToDeg));
    }
    for (size_t w = 0; w < c.windows.size(); ++w) {
      if (!have_prev || t_s < c.windows[w][0] || t_s >= c.windows[w][1]) continue;
      Accumulator& a = acc[w];
      for (int i = 0; i < 2; ++i) {
        const Eigen::Vector3d w_W = truth.q_WP * truth.ball[i].w_PBall_P;
        a.rolled_W[i] += radius_m[i] * w_W.cross(n_W) * dt_s;
        const Eigen::Vector3d step_W = truth.ball[i].p_WC - p_WC_prev[i];
        a.true_W[i] += step_W - n_W * n_W.dot(step_W);
      }
      a.normal_sum += truth.ball[0].normal_force_n;
      if (++a.ticks % 10 == 0) {
        for (int i = 0; i < 2; ++i) {
          a.rolled_sum[i] += a.rolled_W[i].norm();
          a.true_sum[i] += a.true_W[i].norm();
          a.rolled_W[i].setZero();
          a.true_W[i].setZero();
        }
      }
    }
    for (int i = 0; i < 2; ++i) p_WC_prev[i] = truth.ball[i].p_WC;
    have_prev = true;
    if (!plant.EndTick(motors_off)) {
      result.ok = false;
      return result;
    }
  }
  for (int i = 0; i < 2; ++i) result.contact_share[i] /= std::max(1, path_ticks);
  for (size_t w = 0; w < c.windows.size(); ++w) {
    for (int i = 0; i < 2; ++i) {
      result.windows[w].true_m[i] = acc[w].true_sum[i];
      result.windows[w].lost[i] =
          acc[w].true_sum[i] > 0 ? 1.0 - acc[w].rolled_sum[i] / acc[w].true_sum[i] : 0.0;
    }
    result.windows[w].mean_normal_n = acc[w].ticks > 0 ? acc[w].normal_sum / acc[w].ticks : 0.0;
  }
  return result;
}

}  // namespace tacsim::sim::testing
