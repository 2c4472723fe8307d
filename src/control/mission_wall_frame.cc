#include "control/mission_wall_frame.h"

#include <cmath>

#include "core/rotation.h"

namespace tacsim::control {

double YawOfYAxis(const Eigen::Matrix3d& R_WA) {
  // y axis of Rz(a) is (-sin a, cos a, 0)
  return WrapAngle(std::atan2(-R_WA(0, 1), R_WA(1, 1)));
}

WallFrameEstimate EstimateWallFrame(const EeGeometry& geometry, const Eigen::Vector3d& p_WB,
                                    const Eigen::Matrix3d& R_WB, double d_m, double theta_rad) {
  const EePose tcp = ForwardKinematics(geometry, p_WB, R_WB, d_m, theta_rad);
  WallFrameEstimate estimate;
  estimate.yaw_WS_rad = YawOfYAxis(tcp.R_WO);
  estimate.R_WS = Rz(estimate.yaw_WS_rad);
  estimate.p_WO_c = tcp.p_WO;
  return estimate;
}

}  // namespace tacsim::control
