#pragma once
// Ground truth of the contact phase in the wall frame S (paper eq 17), from the logged mocap
// poses of body and wall and the measured joints, as the paper's evaluation did.

#include <Eigen/Core>
#include <vector>

#include "core/kinematics.h"
#include "metrics/contact_phase.h"
#include "metrics/run_log.h"

namespace tacsim::metrics {

/// Which truth the metrics score against. kMocap is the paper's (eq 17: the motion-capture poses
/// and the measured joints); kPhysical exists only in simulation: the true wall pose and the
/// simulated sensing-ball tip, where the ball touches the wall (no mocap noise, no encoder error).
enum class TruthSource { kMocap, kPhysical };

struct WallFrameTruth {
  int64_t t_us = 0;
  Eigen::Vector3d p_SO = Eigen::Vector3d::Zero();  ///< TCP in S (eq 17)
  Eigen::Vector3d p_SB = Eigen::Vector3d::Zero();  ///< body in S
  double gamma_SB_rad = 0.0;                       ///< body yaw relative to the wall
};

/// The true wall frame S in W: orientation of the mocap wall at t_c, origin the true TCP
/// p_WO,true(t_c) (forward kinematics of the mocap body pose and the measured joints, eq 10).
struct TrueWallFrame {
  Eigen::Matrix3d R_WS = Eigen::Matrix3d::Identity();
  Eigen::Vector3d p_WS = Eigen::Vector3d::Zero();
};

/// TrueWallFrame from the row `contact` (the first row at or after t_c). kPhysical: orientation
/// Rz(true wall yaw), origin the simulated ball tip at t_c.
TrueWallFrame TrueWallFrameAt(const LogRow& contact, const EeGeometry& geometry,
                              TruthSource source = TruthSource::kMocap);

/// Truth in S for every row from the row at t_contact_us on (empty when there is no contact).
/// S: origin p_WO,true(t_c), orientation the mocap wall's. The measured theta enters the forward
/// kinematics as the median of the row and its neighbours (rejects rotary read failures).
/// kPhysical: the simulated tip, body pose and wall yaw of every row in that frame.
std::vector<WallFrameTruth> WallFrameTruthFrom(const std::vector<LogRow>& rows,
                                               int64_t t_contact_us, const EeGeometry& geometry,
                                               TruthSource source = TruthSource::kMocap);

}  // namespace tacsim::metrics
