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

void TactileInertialFilter::Reset() {
  started_ = false;
  for (int i = 0; i < 3; ++i) {
    x_[i].setZero();
    P_[i].setZero();
  }
  history_size_ = 0;
  history_head_ = 0;
  t_last_yaw_fix_us_ = -1;
  rebase_wall_fixes_ = false;
  wall_fix_offset_xz_.setZero();
  estimate_ = InertialEstimate();
}

void TactileInertialFilter::Start(const WallFrameInW& wall, const InitialBodyState& body,
                                  const AttitudeSample& body_attitude) {
  Reset();
  started_ = true;
  wall_ = wall;
  R_WS_ = Rz(wall.yaw_WS_rad);
  const Eigen::Vector3d p_SB = R_WS_.transpose() * (body.p_WB - wall.p_WO_c);
  const Eigen::Vector3d v_SB_S = R_WS_.transpose() * body.v_WB_W;
  const Eigen::Vector3d sigma(kInitialPositionSigma_m, kInitialVelocitySigma_mps,
                              kInitialBiasSigma_mps2);
  for (int i = 0; i < 3; ++i) {
    x_[i] = Eigen::Vector3d(p_SB[i], v_SB_S[i], 0.0);
    P_[i] = sigma.cwiseAbs2().asDiagonal();
  }
  q_WI_ = body_attitude.q_WI;
  psi_offset_rad_ = WrapAngle(HeadingOf(body.q_WB) - HeadingOf(body_attitude.q_WI));
  t_us_ = body.t_us;
  Push(t_us_, HeadingOf(q_WI_));
  Publish();
}

void TactileInertialFilter::OnImu(const ImuSample& imu, const AttitudeSample& body_attitude) {
  if (!started_) return;
  gyro_radps_ = imu.gyro_radps;
  if (imu.t_us <= t_us_) {
    Publish();
    return;
  }
  const double dt_s = 1e-6 * static_cast<double>(imu.t_us - t_us_);
  // the orientation of the interval's start (the sample's own would add one IMU period of lead)
  const Eigen::Matrix3d R_WB = Rz(psi_offset_rad_) * q_WI_.toRotationMatrix();
  const Eigen::Vector3d a_W = R_WB * imu.accel_mps2 - kGravity_mps2 * Eigen::Vector3d::UnitZ();
  Predict(dt_s, R_WS_.transpose() * a_W);
  q_WI_ = body_attitude.q_WI;
  t_us_ = imu.t_us;
  Push(t_us_, HeadingOf(q_WI_));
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
    x_[i] = F * x_[i] + Eigen::Vector3d(0.5 * dt2, dt_s, 0.0) * a_S[i];
    P_[i] = F * P_[i] * F.transpose() + Q;
  }
}

void TactileInertialFilter::OnWallFix(int64_t t_us, const Eigen::Vector3d& p_SB) {
  if (!started_) return;
  if (rebase_wall_fixes_) {
    double x_m = 0.0, z_m = 0.0, unused_rad = 0.0;
    if (Lookup(t_us, 0, &x_m, &unused_rad) && Lookup(t_us, 2, &z_m, &unused_rad)) {
      wall_fix_offset_xz_ = Eigen::Vector2d(x_m - p_SB.x(), z_m - p_SB.z());
      rebase_wall_fixes_ = false;
      ++estimate_.wall_rebases;
    }
  }
  const bool x_used =
      CorrectPosition(0, t_us, p_SB.x() + wall_fix_offset_xz_.x(), params_.wall_fix_noise_m);
  const bool z_used =
      CorrectPosition(2, t_us, p_SB.z() + wall_fix_offset_xz_.y(), params_.wall_fix_noise_m);
  if (x_used && z_used) {
    ++estimate_.wall_fixes;
    estimate_.t_last_fix_us = std::max(estimate_.t_last_fix_us, t_us);
  }
  Publish();
}

void TactileInertialFilter::OnJointsInContact(const JointSample& joints) {
  if (!started_) return;
  // heading: the plate lies flat on the wall, R_WO = R_WB Rz(theta) has the wall's yaw
  double unused_m = 0.0, yaw_WI_rad = 0.0;
  if (!Lookup(joints.t_us, 1, &unused_m, &yaw_WI_rad)) {
    ++estimate_.fixes_too_old;
    return;
  }
  const double yaw_measured_rad = wall_.yaw_WS_rad - joints.theta_rad;
  const double innovation = WrapAngle(yaw_measured_rad - (psi_offset_rad_ + yaw_WI_rad));
  if (std::abs(innovation) > params_.joint_gate_deg * kDegToRad) {
    ++estimate_.joint_fixes_gated;
    return;
  }
  const double dt_s =
      t_last_yaw_fix_us_ < 0
          ? 0.0
          : std::min(1.0, 1e-6 * static_cast<double>(joints.t_us - t_last_yaw_fix_us_));
  const double gain = 1.0 - std::exp(-std::max(0.0, dt_s) / params_.yaw_time_constant_s);
  psi_offset_rad_ = WrapAngle(psi_offset_rad_ + gain * innovation);
  t_last_yaw_fix_us_ = std::max(t_last_yaw_fix_us_, joints.t_us);
  ++estimate_.yaw_fixes;
  // wall normal: the TCP is on the wall (y_SO = 0), the body sits the arm's length in front
  const Eigen::Matrix3d R_SB = R_WS_.transpose() * Rz(psi_offset_rad_) * q_WI_.toRotationMatrix();
  const double y_SB_m = -(R_SB * TcpInBody(geometry_, joints.d_m, joints.theta_rad)).y();
  if (CorrectPosition(1, joints.t_us, y_SB_m, params_.normal_fix_noise_m)) {
    ++estimate_.normal_fixes;
    estimate_.t_last_fix_us = std::max(estimate_.t_last_fix_us, joints.t_us);
  }
  Publish();
}

bool TactileInertialFilter::CorrectPosition(int axis, int64_t t_us, double measured_m,
                                            double sigma_m) {
  double predicted_m = 0.0, unused_rad = 0.0;
  if (!Lookup(t_us, axis, &predicted_m, &unused_rad)) {
    ++estimate_.fixes_too_old;
    return false;
  }
  Eigen::Matrix3d& P = P_[axis];
  const double innovation_variance = P(0, 0) + sigma_m * sigma_m;
  const Eigen::Vector3d K = P.col(0) / innovation_variance;
  const Eigen::Vector3d correction = K * (measured_m - predicted_m);
  x_[axis] += correction;
  P -= K * P.row(0);
  P = 0.5 * (P + P.transpose());
  // the buffered predictions get the same position correction, so the next delayed fix is
  // compared against a prediction that already knows this one
  for (int k = 0; k < history_size_; ++k) {
    history_[(history_head_ - k + kHistoryCapacity) % kHistoryCapacity].p_SB[axis] += correction[0];
  }
  return true;
}

void TactileInertialFilter::Push(int64_t t_us, double yaw_WI_rad) {
  history_head_ = (history_head_ + 1) % kHistoryCapacity;
  HistoryEntry& entry = history_[history_head_];
  entry.t_us = t_us;
  for (int i = 0; i < 3; ++i) entry.p_SB[i] = x_[i][0];
  entry.yaw_WI_rad = yaw_WI_rad;
  history_size_ = std::min(history_size_ + 1, kHistoryCapacity);
}

bool TactileInertialFilter::Lookup(int64_t t_us, int axis, double* position_m,
                                   double* yaw_WI_rad) const {
  if (history_size_ == 0) return false;
  const HistoryEntry& newest = history_[history_head_];
  if (t_us >= newest.t_us) {  // a fix from this tick (or ahead of the IMU): the current state
    *position_m = x_[axis][0];
    *yaw_WI_rad = newest.yaw_WI_rad;
    return true;
  }
  for (int k = 1; k < history_size_; ++k) {
    const HistoryEntry& older = history_[(history_head_ - k + kHistoryCapacity) % kHistoryCapacity];
    if (older.t_us <= t_us) {
      const HistoryEntry& newer =
          history_[(history_head_ - k + 1 + kHistoryCapacity) % kHistoryCapacity];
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
  return estimate_.t_last_fix_us < 0 ? -1 : t_us - estimate_.t_last_fix_us;
}

void TactileInertialFilter::Publish() {
  InertialEstimate& e = estimate_;
  e.t_us = t_us_;
  e.valid = started_;
  for (int i = 0; i < 3; ++i) {
    e.p_SB[i] = x_[i][0];
    e.v_SB_S[i] = x_[i][1];
    e.accel_bias_S[i] = x_[i][2];
  }
  e.p_WB = wall_.p_WO_c + R_WS_ * e.p_SB;
  e.v_WB_W = R_WS_ * e.v_SB_S;
  e.q_WB = Eigen::Quaterniond(Rz(psi_offset_rad_) * q_WI_.toRotationMatrix()).normalized();
  e.w_WB_B = gyro_radps_;
  e.psi_offset_rad = psi_offset_rad_;
  e.wall_fix_offset_xz = wall_fix_offset_xz_;
}

}  // namespace tacsim::estimator
