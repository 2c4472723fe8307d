#include "metrics/contact_truth.h"

#include <algorithm>

#include "core/rotation.h"

namespace tacsim::metrics {
namespace {

// The measured theta of row i, median of rows i-1..i+1: a rotary read failure (raw 0 -> +14.59
// deg, the authors' joint-encoder firmware) is one 25 Hz sample, so it lands in one 20 Hz row at
// most, and without this the truth's TCP would jump by centimetres and back (a false path length of
// several cm per failure, and windows counted as not functional).
double TruthThetaRad(const std::vector<LogRow>& rows, size_t i) {
  if (i == 0 || i + 1 >= rows.size()) return rows[i].joint_theta_rad;
  double a = rows[i - 1].joint_theta_rad, b = rows[i].joint_theta_rad,
         c = rows[i + 1].joint_theta_rad;
  return std::max(std::min(a, b), std::min(std::max(a, b), c));
}

TrueWallFrame WallFrameAt(const LogRow& contact, double theta_rad, const EeGeometry& geometry) {
  TrueWallFrame frame;
  frame.R_WS = contact.mocap_q_W_wall.toRotationMatrix();
  frame.p_WS =
      ForwardKinematics(geometry, contact.mocap_p_WB, contact.mocap_q_WB.toRotationMatrix(),
                        contact.joint_d_m, theta_rad)
          .p_WO;
  return frame;
}

TrueWallFrame PhysicalWallFrameAt(const LogRow& contact) {
  TrueWallFrame frame;
  frame.R_WS = Rz(contact.yaw_W_wall_rad);
  frame.p_WS = contact.p_WO;
  return frame;
}

std::vector<WallFrameTruth> PhysicalTruthFrom(const std::vector<LogRow>& rows, size_t first) {
  const TrueWallFrame frame = PhysicalWallFrameAt(rows[first]);
  std::vector<WallFrameTruth> truth;
  truth.reserve(rows.size() - first);
  for (size_t i = first; i < rows.size(); ++i) {
    const LogRow& row = rows[i];
    WallFrameTruth t;
    t.t_us = row.t_us;
    t.p_SO = frame.R_WS.transpose() * (row.p_WO - frame.p_WS);
    t.p_SB = frame.R_WS.transpose() * (row.p_WB - frame.p_WS);
    t.gamma_SB_rad = WrapAngle(YawOf(row.q_WB.toRotationMatrix()) - row.yaw_W_wall_rad);
    truth.push_back(t);
  }
  return truth;
}

}  // namespace

TrueWallFrame TrueWallFrameAt(const LogRow& contact, const EeGeometry& geometry,
                              TruthSource source) {
  if (source == TruthSource::kPhysical) return PhysicalWallFrameAt(contact);
  return WallFrameAt(contact, contact.joint_theta_rad, geometry);
}

std::vector<WallFrameTruth> WallFrameTruthFrom(const std::vector<LogRow>& rows,
                                               int64_t t_contact_us, const EeGeometry& geometry,
                                               TruthSource source) {
  std::vector<WallFrameTruth> truth;
  if (t_contact_us < 0) return truth;
  const size_t first = FirstRowAt(rows, t_contact_us);
  if (first >= rows.size()) return truth;
  if (source == TruthSource::kPhysical) return PhysicalTruthFrom(rows, first);
  const TrueWallFrame frame = WallFrameAt(rows[first], TruthThetaRad(rows, first), geometry);
  const double yaw_WS = YawOf(frame.R_WS);
  truth.reserve(rows.size() - first);
  for (size_t i = first; i < rows.size(); ++i) {
    const LogRow& row = rows[i];
    const Eigen::Matrix3d R_WB = row.mocap_q_WB.toRotationMatrix();
    const Eigen::Vector3d p_WO =
        ForwardKinematics(geometry, row.mocap_p_WB, R_WB, row.joint_d_m, TruthThetaRad(rows, i))
            .p_WO;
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
