#pragma once
// A kinematic stand-in for the vehicle, the end-effector and the wall, for the mission tests only.
//
// - vehicle: the body moves a fraction `lag` of the way to the position setpoint each tick
//   (lag = 1: follows instantly); the yaw follows yaw_des instantly; no tilt.
// - wall: vertical plane through `wall_point` at `wall_yaw_rad` (scenario convention: 0 faces -y_W,
//   CCW positive), R_WS_true = Rz(pi + yaw); an optional profile moves the surface toward the UAV
//   as a function of the along-wall coordinate a = x_S_true of the TCP relative to wall_point,
//   an optional recess moves it away as a function of time.
// - joints: while the TCP (with the hinge flat on the wall, theta = yaw(S) - yaw(B)) would be
//   behind the surface, the slide compresses so that the tip lies on the surface:
//   d = -penetration / cos(theta), clamped to the stroke; otherwise d = 0 and theta = 0.
// - trackball: counts the tip's motion along the wall (x_S, z_S) while in contact, with k.

#include <Eigen/Core>
#include <Eigen/Geometry>
#include <cmath>
#include <functional>

#include "control/mission_types.h"
#include "core/kinematics.h"
#include "core/rotation.h"

namespace tacsim::control::test {

class FakeWorld {
 public:
  FakeWorld(const EeGeometry& geometry, double wall_yaw_rad, const Eigen::Vector2d& wall_point,
            const Eigen::Vector3d& p_WB_start, double yaw_start_rad)
      : geometry_(geometry),
        R_WS_true_(Rz(kPi + wall_yaw_rad)),
        q_W_(wall_point.x(), wall_point.y(), 0.0),
        p_WB_(p_WB_start),
        yaw_rad_(yaw_start_rad) {}

  double lag = 1.0;           ///< fraction of the setpoint error removed per tick
  double yaw_bias_rad = 0.0;  ///< yaw tracking error: yaw = yaw_des + bias
  double stroke_m = 0.05;     ///< compression limit
  double k_m_per_count = kPi * 0.019 / 425.0;
  int64_t period_us = 50000;  ///< one tick
  /// Surface displacement toward the UAV [m] as a function of the along-wall coordinate [m].
  std::function<double(double)> profile = [](double) { return 0.0; };
  /// Surface displacement away from the UAV [m] as a function of the tick time [us] (a wall
  /// that steps back for a while: a contact loss in any phase).
  std::function<double(int64_t)> recess = [](int64_t) { return 0.0; };
  /// Sideways (x_B) offset of the body from its setpoint while the plate touches the wall [m]:
  /// the push-off the approach turn reads for its direction (a soft spring's first touch can
  /// push the wrong way).
  double sideways_push_m = 0.0;

  const Eigen::Matrix3d& R_WS_true() const { return R_WS_true_; }
  const Eigen::Vector3d& p_WB() const { return p_WB_; }
  double yaw_rad() const { return yaw_rad_; }
  bool touching() const { return touching_; }
  double d_m() const { return d_m_; }
  double theta_rad() const { return theta_rad_; }
  /// Tip position in W from the current body pose and joints.
  Eigen::Vector3d TipW() const {
    return ForwardKinematics(geometry_, p_WB_, Rz(yaw_rad_), d_m_, theta_rad_).p_WO;
  }
  /// A point in the true wall frame coordinates relative to wall_point (x along, y normal).
  Eigen::Vector3d InTrueWall(const Eigen::Vector3d& p_W) const {
    return R_WS_true_.transpose() * (p_W - q_W_);
  }

  /// Samples at tick time t_us from the current state (call once per tick, before Step).
  MissionInputs Sense(int64_t t_us) {
    t_us_ = t_us;
    UpdateJoints();
    MissionInputs in;
    in.t_us = t_us;
    in.body.t_us = t_us;
    in.body.p_W = p_WB_;
    in.body.q_W = Eigen::Quaterniond(Eigen::AngleAxisd(yaw_rad_, Eigen::Vector3d::UnitZ()));
    in.joint.t_us = t_us;
    in.joint.d_m = d_m_;
    in.joint.theta_rad = theta_rad_;
    const double dt_s = 1e-6 * static_cast<double>(period_us);
    in.joint.d_vel_mps = have_previous_ ? (d_m_ - d_previous_m_) / dt_s : 0.0;
    in.joint.theta_vel_radps = have_previous_ ? (theta_rad_ - theta_previous_rad_) / dt_s : 0.0;
    in.trackball.t_us = t_us;
    in.trackball.counts_x = counts_x_;
    in.trackball.counts_z = counts_z_;
    d_previous_m_ = d_m_;
    theta_previous_rad_ = theta_rad_;
    have_previous_ = true;
    return in;
  }

  /// Moves the vehicle toward the mission's setpoint (call once per tick, after Step).
  void Apply(const MissionOutput& out) {
    const Eigen::Vector3d push_W =
        (touching_ ? sideways_push_m : 0.0) * (Rz(yaw_rad_) * Eigen::Vector3d::UnitX());
    p_WB_ += lag * (out.p_WB_des + push_W - p_WB_);
    yaw_rad_ = out.yaw_des_rad + yaw_bias_rad;
    // the end stop of the slide blocks the vehicle: push it back along the wall normal
    const double excess_m = Penetration() - stroke_m * std::cos(ThetaFlat());
    if (excess_m > 0.0) p_WB_ += excess_m * R_WS_true_.col(1);
  }

 private:
  // hinge angle that lays the EE flat on the wall (paper sign)
  double ThetaFlat() const {
    return WrapAngle(std::atan2(R_WS_true_(1, 0), R_WS_true_(0, 0)) - yaw_rad_);
  }

  // how far the uncompressed TCP (hinge flat) would be behind the surface, along the normal
  double Penetration() const {
    const Eigen::Vector3d p_free =
        ForwardKinematics(geometry_, p_WB_, Rz(yaw_rad_), 0.0, ThetaFlat()).p_WO;
    const double along_m = R_WS_true_.col(0).dot(p_free - q_W_);
    return profile(along_m) - recess(t_us_) - R_WS_true_.col(1).dot(p_free - q_W_);
  }

  void UpdateJoints() {
    const double theta_flat = ThetaFlat();
    const double penetration_m = Penetration();
    const bool touching = penetration_m > 0.0;
    if (touching) {
      theta_rad_ = theta_flat;
      d_m_ = std::max(-stroke_m, -penetration_m / std::cos(theta_flat));
    } else {
      theta_rad_ = 0.0;
      d_m_ = 0.0;
    }
    const Eigen::Vector3d tip_S = InTrueWall(TipW());
    if (touching && touching_) {
      carry_x_ += (tip_S.x() - tip_previous_S_.x()) / k_m_per_count;
      carry_z_ += (tip_S.z() - tip_previous_S_.z()) / k_m_per_count;
      const double whole_x = std::trunc(carry_x_);
      const double whole_z = std::trunc(carry_z_);
      counts_x_ += static_cast<int64_t>(whole_x);
      counts_z_ += static_cast<int64_t>(whole_z);
      carry_x_ -= whole_x;
      carry_z_ -= whole_z;
    }
    tip_previous_S_ = tip_S;
    touching_ = touching;
  }

  EeGeometry geometry_;
  int64_t t_us_ = 0;
  Eigen::Matrix3d R_WS_true_;
  Eigen::Vector3d q_W_;
  Eigen::Vector3d p_WB_;
  double yaw_rad_;
  bool touching_ = false;
  double d_m_ = 0.0;
  double theta_rad_ = 0.0;
  bool have_previous_ = false;
  double d_previous_m_ = 0.0;
  double theta_previous_rad_ = 0.0;
  Eigen::Vector3d tip_previous_S_ = Eigen::Vector3d::Zero();
  double carry_x_ = 0.0;
  double carry_z_ = 0.0;
  int64_t counts_x_ = 0;
  int64_t counts_z_ = 0;
};

}  // namespace tacsim::control::test
