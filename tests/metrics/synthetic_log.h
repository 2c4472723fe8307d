#pragma once
// Test helpers: log rows of a hand-made contact phase. The true TCP path is drawn in the wall
// plane of S; the mocap body and wall poses are built from it by hand (inverse of eq 17 with the
// vehicle aligned, R_SB = I), and the estimate is either given directly or left to the estimator
// via cumulative trackball counts of the path with a chosen trackball constant and heading.

#include <Eigen/Core>
#include <Eigen/Geometry>
#include <cmath>
#include <functional>
#include <vector>

#include "core/kinematics.h"
#include "core/rotation.h"
#include "metrics/run_log.h"

namespace tacsim::metrics::test {

/// Nominal trackball constant pi * 0.019 / 425 [m/count].
constexpr double kK0 = 3.14159265358979323846 * 0.019 / 425.0;
constexpr double kDeg = 3.14159265358979323846 / 180.0;

struct SyntheticOptions {
  double wall_yaw_deg = 0.0;            ///< S = Rz(pi + yaw) in W
  Eigen::Vector3d p_WS{0.3, 2.0, 1.6};  ///< TCP at t_c in W
  int64_t dt_us = 50000;                ///< 20 Hz rows
  int64_t t_contact_us = 2000000;       ///< rows before it are not in contact
  double d_m = -0.003;                  ///< measured compression
  double theta_rad = 0.0;               ///< measured revolute joint
  double phi_imu_rad = 0.0;             ///< logged EE-IMU heading
  int pre_contact_rows = 10;
  int post_contact_rows = 0;  ///< rows after the path, not in contact (the vehicle departs)
};

/// Points of a wall-plane path p(s) = f(t) sampled every dt for duration_s.
inline std::vector<Eigen::Vector2d> SamplePath(const std::function<Eigen::Vector2d(double)>& f,
                                               double duration_s, double dt_s = 0.05) {
  std::vector<Eigen::Vector2d> points;
  const int n = static_cast<int>(std::lround(duration_s / dt_s));
  for (int i = 0; i <= n; ++i) points.push_back(f(i * dt_s));
  return points;
}

/// A straight line at speed_mps along direction_deg in the wall plane (0 = x_S).
inline std::vector<Eigen::Vector2d> Line(double length_m, double speed_mps = 0.1,
                                         double direction_deg = 0.0) {
  const Eigen::Vector2d u(std::cos(direction_deg * kDeg), std::sin(direction_deg * kDeg));
  return SamplePath([&](double t) -> Eigen::Vector2d { return speed_mps * t * u; },
                    length_m / speed_mps);
}

/// Rotation of wall-plane vectors (x, z) by angle about +y_S: the (x, z) part of Ry(angle).
inline Eigen::Vector2d RotateAboutWallNormal(const Eigen::Vector2d& p, double angle_rad) {
  const Eigen::Vector3d q = Ry(angle_rad) * Eigen::Vector3d(p.x(), 0.0, p.y());
  return {q.x(), q.z()};
}

/// Log rows: pre-contact rows at the start point, then one in-contact row per path point with
/// the estimate `p_est` (same length as p_true; the estimate columns are p_est, valid in contact,
/// gamma_SB,est = -theta, p_SB,est = p_SO,est - tcp offset), then post-contact rows.
inline std::vector<LogRow> MakeLog(const std::vector<Eigen::Vector2d>& p_true,
                                   const std::vector<Eigen::Vector2d>& p_est,
                                   const SyntheticOptions& o = {},
                                   const EeGeometry& geometry = {}) {
  const Eigen::Matrix3d R_WS = Rz(kPi + o.wall_yaw_deg * kDegToRad);
  // vehicle aligned with the wall except for the joint: R_WB = R_WS Rz(-theta)
  const Eigen::Matrix3d R_WB = R_WS * Rz(-o.theta_rad);
  const Eigen::Vector3d tcp_B = TcpInBody(geometry, o.d_m, o.theta_rad);
  std::vector<LogRow> rows;
  const size_t n = p_true.size();
  const int total = o.pre_contact_rows + static_cast<int>(n) + o.post_contact_rows;
  for (int k = 0; k < total; ++k) {
    const int i = k - o.pre_contact_rows;
    const size_t j = static_cast<size_t>(std::clamp(i, 0, static_cast<int>(n) - 1));
    LogRow row;
    row.t_us = o.t_contact_us + static_cast<int64_t>(i) * o.dt_us;
    row.tb_t_us = row.joint_t_us = row.imu_t_us = row.t_us;
    const bool contact = i >= 0 && i < static_cast<int>(n);
    const Eigen::Vector3d p_SO(p_true[j].x(), 0.0, p_true[j].y());
    const Eigen::Vector3d p_WO = o.p_WS + R_WS * p_SO;
    row.p_WO = p_WO;
    row.mocap_q_WB = row.q_WB = Eigen::Quaterniond(R_WB);
    row.mocap_p_WB = row.p_WB = p_WO - R_WB * tcp_B;
    row.mocap_q_W_wall = Eigen::Quaterniond(R_WS);
    row.mocap_p_W_wall = row.p_W_wall = o.p_WS;
    row.yaw_W_wall_rad = kPi + o.wall_yaw_deg * kDegToRad;  // R_WS = Rz(yaw), as the sim logs it
    row.joint_d_m = row.d_m = contact ? o.d_m : 0.0;
    row.joint_theta_rad = row.theta_rad = o.theta_rad;
    row.phi_imu_rad = o.phi_imu_rad;
    row.in_contact = contact;
    row.aligned = contact;
    row.trajectory_active = contact;
    row.est_valid = contact;
    const size_t e = std::min(j, p_est.size() - 1);
    row.p_SO_est = Eigen::Vector3d(p_est[e].x(), 0.0, p_est[e].y());
    row.p_SB_est = row.p_SO_est - R_WS.transpose() * R_WB * tcp_B;
    row.gamma_SB_est_rad = -o.theta_rad;
    // the pre-contact rows sit at the start, the post-contact ones at the end
    if (i < 0) row.p_SO_est.setZero();
    rows.push_back(row);
  }
  return rows;
}

/// Writes cumulative trackball counts of the true path into `rows` (in-contact rows; the others
/// hold the previous value): a ball with constant k_true_m_per_count whose O frame is turned by
/// heading_true_rad about y_S, i.e. counts = round(Ry(heading)^T p_SO / k_true). The logged
/// phi_imu_rad stays what `MakeLog` put (the heading the estimator believes).
inline void WriteCounts(const std::vector<Eigen::Vector2d>& p_true, double k_true_m_per_count,
                        double heading_true_rad, int pre_contact_rows, std::vector<LogRow>* rows) {
  int64_t cx = 0, cz = 0;
  for (size_t k = 0; k < rows->size(); ++k) {
    const int i = static_cast<int>(k) - pre_contact_rows;
    if (i >= 0 && i < static_cast<int>(p_true.size())) {
      const Eigen::Vector2d p_O = RotateAboutWallNormal(p_true[i], -heading_true_rad);
      cx = std::llround(p_O.x() / k_true_m_per_count);
      cz = std::llround(p_O.y() / k_true_m_per_count);
    }
    (*rows)[k].tb_counts_x = cx;
    (*rows)[k].tb_counts_z = cz;
  }
}

}  // namespace tacsim::metrics::test
