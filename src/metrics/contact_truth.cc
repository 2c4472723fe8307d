#include "metrics/contact_truth.h"

#include "core/rotation.h"

namespace tacsim::metrics {

TrueWallFrame TrueWallFrameAt(const LogRow& contact, const EeGeometry& geometry) {
  TrueWallFrame frame;
  frame.R_WS = contact.mocap_q_W_wall.toRotationMatrix();
  frame.p_WS =
      ForwardKinematics(geometry, contact.mocap_p_WB, contact.mocap_q_WB.toRotationMatrix(),
                        contact.joint_d_m, contact.joint_theta_rad)
          .p_WO;
  return frame;
}

std::vector<WallFrameTruth> WallFrameTruthFrom(const std::vector<LogRow>& rows,
                                               int64_t t_contact_us, const EeGeometry& geometry) {
  std::vector<WallFrameTruth> truth;
  if (t_contact_us < 0) return truth;
  const size_t first = FirstRowAt(rows, t_contact_us);
  if (first >= rows.size()) return truth;
  const TrueWallFrame frame = TrueWallFrameAt(rows[first], geometry);
  const double yaw_WS = YawOf(frame.R_WS);
  truth.reserve(rows.size() - first);
  for (size_t i = first; i < rows.size(); ++i) {
    const LogRow& row = rows[i];
    const Eigen::Matrix3d R_WB = row.mocap_q_WB.toRotationMatrix();
    const Eigen::Vector3d p_WO =
        ForwardKinematics(geometry, row.mocap_p_WB, R_WB, row.joint_d_m, row.joint_theta_rad).p_WO;
    WallFrameTruth t;
    t.t_us = row.t_us;
    t.p_SO = frame.R_WS.transpose() * (p_WO - frame.p_WS);
    t.p_SB = frame.R_WS.transpose() * (row.mocap_p_WB - frame.p_WS);
    t.gamma_SB_rad = WrapAngle(YawOf(R_WB) - yaw_WS);
    truth.push_back(t);
  }
  return truth;
}

}  // namespace tacsim::metrics
