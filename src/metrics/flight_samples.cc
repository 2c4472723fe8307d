#include "metrics/flight_samples.h"

#include <cmath>

#include "core/rotation.h"
#include "sensors/attitude_filter.h"

namespace tacsim::metrics {
namespace {

std::int64_t Micros(double t_s) { return std::llround(t_s * 1e6); }

}  // namespace

LogRow FlightSampleToLogRow(const FlightSample& s, const FlightCsvOptions& options) {
  LogRow row;
  row.t_us = s.t_us;
  // trackball: cumulative mouse axes -> O axes
  const TrackballAxisMap& map = options.axis_map;
  row.tb_t_us = row.t_us;
  row.tb_counts_x = map.x_sign * s.mouse_counts[map.x_source];
  row.tb_counts_z = map.z_sign * s.mouse_counts[map.z_source];
  row.tb2_counts_x = map.x_sign * s.mouse2_counts[map.x_source];
  row.tb2_counts_z = map.z_sign * s.mouse2_counts[map.z_source];
  // joints: d as published; theta from the authors' sign (theta_code = -theta_paper)
  row.joint_t_us = s.joint_t_us;
  row.joint_d_m = s.joint_d_m;
  row.joint_theta_rad = -s.joint_theta_code_rad;
  // EE IMU: gravity-referenced angles of the quaternion, as the simulated EE attitude
  row.imu_t_us = s.imu_t_us;
  const sensors::GravityAngles angles = sensors::GravityAnglesOf(s.imu_q_WI);
  row.phi_imu_rad = angles.phi_rad;
  row.theta_imu_rad = angles.theta_rad;
  // motion capture (also the "truth" columns: a real flight has no other)
  row.mocap_p_WB = s.body_p;
  row.mocap_q_WB = s.body_q;
  row.mocap_p_W_wall = s.wall_p;
  const Eigen::Matrix3d R_wall_offset = Rz(options.wall_yaw_offset_deg * kDegToRad);
  row.mocap_q_W_wall = Eigen::Quaterniond(s.wall_q.toRotationMatrix() * R_wall_offset);
  row.p_WB = row.mocap_p_WB;
  row.p_WO = ForwardKinematics(options.geometry, row.mocap_p_WB, row.mocap_q_WB.toRotationMatrix(),
                               row.joint_d_m, row.joint_theta_rad)
                 .p_WO;
  row.q_WB = row.mocap_q_WB;
  row.d_m = row.joint_d_m;
  row.theta_rad = row.joint_theta_rad;
  row.p_W_wall = row.mocap_p_W_wall;
  row.yaw_W_wall_rad = YawOf(row.mocap_q_W_wall.toRotationMatrix());
  if (s.in_contact) {
    row.in_contact = *s.in_contact;
  } else {
    // compare in whole microseconds, as the phase does
    row.in_contact = row.t_us >= Micros(options.t_contact_s) &&
                     (options.t_end_s < 0.0 || row.t_us < Micros(options.t_end_s));
  }
  row.trajectory_active = row.in_contact;
  return row;
}

std::vector<LogRow> FlightSamplesToLogRows(const std::vector<FlightSample>& samples,
                                           const FlightCsvOptions& options) {
  std::vector<LogRow> rows;
  rows.reserve(samples.size());
  for (const FlightSample& s : samples) rows.push_back(FlightSampleToLogRow(s, options));
  return rows;
}

}  // namespace tacsim::metrics
