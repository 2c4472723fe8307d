#pragma once
// Test helper: log rows written in the real-flight CSV layout (docs/metrics.md), full precision,
// with the joint and IMU sample times, as the established input a bag replay is compared with.

#include <cstdio>
#include <fstream>
#include <string>
#include <vector>

#include "core/rotation.h"
#include "metrics/run_log.h"

namespace tacsim::metrics::test {

/// Writes `rows` to `path` (default mouse map: X = z_O, Y = x_O; theta_code = -theta; the EE
/// attitude as the quaternion Rx(theta) Ry(phi); the X13 trackball in the optional tb2 columns);
/// returns `path`.
inline std::string WriteFlightLayoutCsv(const std::vector<LogRow>& rows, const std::string& path,
                                        double m_per_count,
                                        double x13_m_per_count = 3.14159265358979323846 * 0.013 /
                                                                 300.0) {
  std::ofstream out(path);
  out << "t_s,tb_mouse_x_m,tb_mouse_y_m,joint_t_s,joint_d_m,joint_theta_code_rad,imu_t_s,imu_qw,"
         "imu_qx,imu_qy,imu_qz,body_x_m,body_y_m,body_z_m,body_qw,body_qx,body_qy,body_qz,"
         "wall_x_m,wall_y_m,wall_z_m,wall_qw,wall_qx,wall_qy,wall_qz,in_contact,tb2_mouse_x_m,"
         "tb2_mouse_y_m\n";
  for (const LogRow& r : rows) {
    const Eigen::Quaterniond q(Rx(r.theta_imu_rad) * Ry(r.phi_imu_rad));
    char line[1536];
    std::snprintf(
        line, sizeof(line),
        "%.6f,%.17g,%.17g,%.6f,%.17g,%.17g,%.6f,%.17g,%.17g,%.17g,%.17g,%.17g,%.17g,"
        "%.17g,%.17g,%.17g,%.17g,%.17g,%.17g,%.17g,%.17g,%.17g,%.17g,%.17g,%.17g,%d,%.17g,"
        "%.17g\n",
        1e-6 * r.tb_t_us, static_cast<double>(r.tb_counts_z) * m_per_count,
        static_cast<double>(r.tb_counts_x) * m_per_count, 1e-6 * r.joint_t_us, r.joint_d_m,
        -r.joint_theta_rad, 1e-6 * r.imu_t_us, q.w(), q.x(), q.y(), q.z(), r.mocap_p_WB.x(),
        r.mocap_p_WB.y(), r.mocap_p_WB.z(), r.mocap_q_WB.w(), r.mocap_q_WB.x(), r.mocap_q_WB.y(),
        r.mocap_q_WB.z(), r.mocap_p_W_wall.x(), r.mocap_p_W_wall.y(), r.mocap_p_W_wall.z(),
        r.mocap_q_W_wall.w(), r.mocap_q_W_wall.x(), r.mocap_q_W_wall.y(), r.mocap_q_W_wall.z(),
        r.in_contact ? 1 : 0, static_cast<double>(r.tb2_counts_z) * x13_m_per_count,
        static_cast<double>(r.tb2_counts_x) * x13_m_per_count);
    out << line;
  }
  return path;
}

}  // namespace tacsim::metrics::test
