#include "estimator/tactile_inertial_filter.h"

#include <algorithm>
#include <cmath>

#include "core/rotation.h"

namespace tacsim::estimator {
namespace {

constexpr double kGravity_mps2 = 9.81;
// initial 1 sigma: mocap position (sub-millimetre), its differenced velocity, the bias unknown
constexpr double kInitialPositionSigma_m = 0.001;
constexpr double kInitialVelocitySigma_mps = 0.03;
constexpr double kInitialBiasSigma_mps2 = 0.1;

double HeadingOf(const Eigen::Quaterniond& q) { return YawOf(q.toRotationMatrix()); }

}  // namespace

TactileInertialFilter::TactileInertialFilter(const TactileInertialParams& params,
                                             const EeGeometry& geometry)
    : params_(params), geometry_(geometry) {
  Reset();
}

void TactileInertialFilter::Reset() { s_ = State{}; }

void TactileInertialFilter::Start(const WallFrameInW& wall, const InitialBodyState& body,
                                  const AttitudeSample& body_attitude) {
  Reset();
  s_.started = true;
  s_.wall = wall;
  s_.R_WS = Rz(wall.yaw_WS_rad);
  const Eigen::Vector3d p_SB = s_.R_WS.transpose() * (body.p_WB - wall.p_WO_c);
  const Eigen::Vector3d v_SB_S = s_.R_WS.transpose() * body.v_WB_W;
  const Eigen::Vector3d sigma(kInitialPositionSigma_m, kInitialVelocitySigma_mps,
                              kInitialBiasSigma_mps2);
  for (int i = 0; i < 3; ++i) {
    s_.x[i] = Eigen::Vector3d(p_SB[i], v_SB_S[i], 0.0);
    s_.P[i] = sigma.cwiseAbs2().asDiagonal();
  }
  s_.q_WI = body_attitude.q_WI;
  s_.psi_offset_rad = WrapAngle(HeadingOf(body.q_WB) - HeadingOf(body_attitude.q_WI));
  s_.t_us = body.t_us;
  Push(s_.t_us, HeadingOf(s_.q_WI));
  Publish();
}

void TactileInertialFilter::OnImu(const ImuSample& imu, const AttitudeSample& body_attitude) {
  if (!s_.started) return;
  s_.gyro_radps = imu.gyro_radps;
  if (imu.t_us <= s_.t_us) {
    Publish();
    return;
  }
  const double dt_s = 1e-6 * static_cast<double>(imu.t_us - s_.t_us);
  // the orientation of the interval's start (the sample's own would add one IMU period of lead)
  const Eigen::Matrix3d R_WB = Rz(s_.psi_offset_rad) * s_.q_WI.toRotationMatrix();
  const Eigen::Vector3d a_W = R_WB * imu.accel_mps2 - kGravity_mps2 * Eigen::Vector3d::UnitZ();
  Predict(dt_s, s_.R_WS.transpose() * a_W);
  s_.q_WI = body_attitude.q_WI;
  s_.t_us = imu.t_us;
  Push(s_.t_us, HeadingOf(s_.q_WI));
  Publish();
}

void TactileInertialFilter::Predict(double dt_s, const Eigen::Vector3d& a_S) {
  const double dt2 = dt_s * dt_s;
  Eigen::Matrix3d F;
  F << 1.0, dt_s, -0.5 * dt2, 0.0, 1.0, -dt_s, 0.0, 0.0, 1.0;
  const double qa = params_.accel_noise_mps2_per_sqrthz * params_.accel_noise_mps2_per_sqrthz;
  const double qb =
      params_.accel_bias_walk_mps3_per_sqrthz * params_.accel_bias_walk_mps3_per_sqrthz;
  // white acceleration (continuous, integrated over dt) and a bias random walk
  Eigen::Matrix3d Q = Eigen::Matrix3d::Zero();
  Q(0, 0) = qa * dt2 * dt_s / 3.0;
  Q(0, 1) = Q(1, 0) = qa * dt2 / 2.0;
  Q(1, 1) = qa * dt_s;
  Q(2, 2) = qb * dt_s;
  for (int i = 0; i < 3; ++i) {
    s_.x[i] = F * s_.x[i] + Eigen::Vector3d(0.5 * dt2, dt_s, 0.0) * a_S[i];
    s_.P[i] = F * s_.P[i] * F.transpose() + Q;
  }
}

void TactileInertialFilter::OnWallFix(int64_t t_us, const Eigen::Vector3d& p_SB) {
  if (!s_.started) return;
  if (s_.rebase_wall_fixes) {
    double x_m = 0.0, z_m = 0.0, unused_rad = 0.0;
    if (Lookup(t_us, 0, &x_m, &unused_rad) && Lookup(t_us, 2, &z_m, &unused_rad)) {
      s_.wall_fix_offset_xz = Eigen::Vector2d(x_m - p_SB.x(), z_m - p_SB.z());
      s_.rebase_wall_fixes = false;
      ++s_.estimate.wall_rebases;
    }
  }
  const bool x_used =
      CorrectPosition(0, t_us, p_SB.x() + s_.wall_fix_offset_xz.x(), params_.wall_fix_noise_m);
  const bool z_used =
      CorrectPosition(2, t_us, p_SB.z() + s_.wall_fix_offset_xz.y(), params_.wall_fix_noise_m);
  if (x_used && z_used) {
    ++s_.estimate.wall_fixes;
    s_.estimate.t_last_fix_us = std::max(s_.estimate.t_last_fix_us, t_us);
  }
  Publish();
}

void TactileInertialFilter::OnJointsInContact(const JointSample& joints) {
  if (!s_.started) return;
  // heading: the plate lies flat on the wall, R_WO = R_WB Rz(theta) has the wall's yaw
  double unused_m = 0.0, yaw_WI_rad = 0.0;
  if (!Lookup(joints.t_us, 1, &unused_m, &yaw_WI_rad)) {
    ++s_.estimate.fixes_too_old;
    return;
  }
  const double yaw_measured_rad = s_.wall.yaw_WS_rad - joints.theta_rad;
  const double innovation = WrapAngle(yaw_measured_rad - (s_.psi_offset_rad + yaw_WI_rad));
  if (std::abs(innovation) > params_.joint_gate_deg * kDegToRad) {
    ++s_.estimate.joint_fixes_gated;
    return;
  }
  const double dt_s =
      s_.t_last_yaw_fix_us < 0
          ? 0.0
          : std::min(1.0, 1e-6 * static_cast<double>(joints.t_us - s_.t_last_yaw_fix_us));
  const double gain = 1.0 - std::exp(-std::max(0.0, dt_s) / params_.yaw_time_constant_s);
  s_.psi_offset_rad = WrapAngle(s_.psi_offset_rad + gain * innovation);
  s_.t_last_yaw_fix_us = std::max(s_.t_last_yaw_fix_us, joints.t_us);
  ++s_.estimate.yaw_fixes;
  // wall normal: the TCP is on the wall (y_SO = 0), the body sits the arm's length in front
  const Eigen::Matrix3d R_SB =
      s_.R_WS.transpose() * Rz(s_.psi_offset_rad) * s_.q_WI.toRotationMatrix();
  const double y_SB_m = -(R_SB * TcpInBody(geometry_, joints.d_m, joints.theta_rad)).y();
  if (CorrectPosition(1, joints.t_us, y_SB_m, params_.normal_fix_noise_m)) {
    ++s_.estimate.normal_fixes;
    s_.estimate.t_last_fix_us = std::max(s_.estimate.t_last_fix_us, joints.t_us);
  }
  Publish();
}

bool TactileInertialFilter::CorrectPosition(int axis, int64_t t_us, double measured_m,
                                            double sigma_m) {
  double predicted_m = 0.0, unused_rad = 0.0;
  if (!Lookup(t_us, axis, &predicted_m, &unused_rad)) {
    ++s_.estimate.fixes_too_old;
    return false;
  }
  Eigen::Matrix3d& P = s_.P[axis];
  const double innovation_variance = P(0, 0) + sigma_m * sigma_m;
  const Eigen::Vector3d K = P.col(0) / innovation_variance;
  const Eigen::Vector3d correction = K * (measured_m - predicted_m);
  s_.x[axis] += correction;
  P -= K * P.row(0);
  P = 0.5 * (P + P.transpose());
  // the buffered predictions get the same position correction, so the next delayed fix is
  // compared against a prediction that already knows this one
  for (int k = 0; k < s_.history_size; ++k) {
    s_.history[(s_.history_head - k + kHistoryCapacity) % kHistoryCapacity].p_SB[axis] +=
        correction[0];
  }
  return true;
}

void TactileInertialFilter::Push(int64_t t_us, double yaw_WI_rad) {
  s_.history_head = (s_.history_head + 1) % kHistoryCapacity;
  HistoryEntry& entry = s_.history[s_.history_head];
  entry.t_us = t_us;
  for (int i = 0; i < 3; ++i) entry.p_SB[i] = s_.x[i][0];
  entry.yaw_WI_rad = yaw_WI_rad;
  s_.history_size = std::min(s_.history_size + 1, kHistoryCapacity);
}

bool TactileInertialFilter::Lookup(int64_t t_us, int axis, double* position_m,
                                   double* yaw_WI_rad) const {
  if (s_.history_size == 0) return false;
  const HistoryEntry& newest = s_.history[s_.history_head];
  if (t_us >= newest.t_us) {  // a fix from this tick (or ahead of the IMU): the current state
    *position_m = s_.x[axis][0];
    *yaw_WI_rad = newest.yaw_WI_rad;
    return true;
  }
  for (int k = 1; k < s_.history_size; ++k) {
    const HistoryEntry& older =
        s_.history[(s_.history_head - k + kHistoryCapacity) % kHistoryCapacity];
    if (older.t_us <= t_us) {
      const HistoryEntry& newer =
          s_.history[(s_.history_head - k + 1 + kHistoryCapacity) % kHistoryCapacity];
      const double span = static_cast<double>(newer.t_us - older.t_us);
      const double w = span > 0.0 ? static_cast<double>(t_us - older.t_us) / span : 1.0;
      *position_m = older.p_SB[axis] + w * (newer.p_SB[axis] - older.p_SB[axis]);
      *yaw_WI_rad = older.yaw_WI_rad + w * WrapAngle(newer.yaw_WI_rad - older.yaw_WI_rad);
      return true;
    }
  }
  return false;
}

int64_t TactileInertialFilter::FixAgeMicros(int64_t t_us) const {
  return s_.estimate.t_last_fix_us < 0 ? -1 : t_us - s_.estimate.t_last_fix_us;
}

void TactileInertialFilter::Publish() {
  InertialEstimate& e = s_.estimate;
  e.t_us = s_.t_us;
  e.valid = s_.started;
  for (int i = 0; i < 3; ++i) {
    e.p_SB[i] = s_.x[i][0];
    e.v_SB_S[i] = s_.x[i][1];
    e.accel_bias_S[i] = s_.x[i][2];
  }
  e.p_WB = s_.wall.p_WO_c + s_.R_WS * e.p_SB;
  e.v_WB_W = s_.R_WS * e.v_SB_S;
  e.q_WB = Eigen::Quaterniond(Rz(s_.psi_offset_rad) * s_.q_WI.toRotationMatrix()).normalized();
  e.w_WB_B = s_.gyro_radps;
  e.psi_offset_rad = s_.psi_offset_rad;
  e.wall_fix_offset_xz = s_.wall_fix_offset_xz;
}

}  // namespace tacsim::estimator
