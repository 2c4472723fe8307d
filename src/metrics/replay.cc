#include "metrics/replay.h"

#include <cstring>

#include "onboard/estimation_path.h"

namespace tacsim::metrics {
namespace {

bool SameBits(double a, double b) { return std::memcmp(&a, &b, sizeof(double)) == 0; }

bool SameBits(const Eigen::Vector3d& a, const Eigen::Vector3d& b) {
  return SameBits(a.x(), b.x()) && SameBits(a.y(), b.y()) && SameBits(a.z(), b.z());
}

}  // namespace

std::vector<LogRow> ReplayEstimator(const std::vector<LogRow>& rows,
                                    const estimator::EstimatorParams& params,
                                    const std::vector<ContactTransition>& transitions,
                                    std::string* warning) {
  estimator::EstimatorParams effective = params;
  using estimator::kTiltSources;
  if (ValueOf(kTiltSources, effective.tilt_source) == estimator::TiltSourceMode::kBodyImu) {
    effective.tilt_source = NameOf(kTiltSources, estimator::TiltSourceMode::kEeImu);
    if (warning != nullptr) {
      *warning =
          "estimator.tilt_source is body_imu but log.csv holds no body attitude: eq 1 uses the EE "
          "attitude in this replay, so p_SB differs from the flown estimate";
    }
  }
  if (ValueOf(estimator::kAttitudePairings, effective.attitude_pairing) ==
          estimator::AttitudePairing::kWindowMean &&
      warning != nullptr) {
    if (!warning->empty()) *warning += "; ";
    *warning +=
        "estimator.attitude_pairing is window_mean but log.csv holds one EE attitude per "
        "trackball sample: the window mean is that sample in this replay, so p_SO differs from "
        "the flown estimate";
  }
  onboard::EstimationPath estimation(effective);
  std::vector<LogRow> out = rows;
  size_t next_transition = 0;
  // each row is one trackball sample with the joint and EE-attitude samples it was paired with
  SensorFlags fresh;
  fresh.joints = true;
  fresh.ee_attitude = true;
  SensorReadings latest;
  estimator::EstimatorOutput estimate;
  for (LogRow& row : out) {
    latest.joints.t_us = row.joint_t_us;
    latest.joints.d_m = row.joint_d_m;
    latest.joints.d_vel_mps = row.joint_d_vel_mps;
    latest.joints.theta_rad = row.joint_theta_rad;
    latest.joints.theta_vel_radps = row.joint_theta_vel_radps;
    latest.ee_attitude.t_us = row.imu_t_us;
    latest.ee_attitude.phi_rad = row.phi_imu_rad;
    latest.ee_attitude.theta_rad = row.theta_imu_rad;
    estimation.OnSamples(latest, fresh);
    // the planner runs before the estimator within a tick
    while (next_transition < transitions.size() && transitions[next_transition].t_us <= row.t_us) {
      const ContactTransition& transition = transitions[next_transition++];
      if (transition.start) {
        estimation.OnContactStarted(transition.t_us);
      } else {
        estimation.OnContactStopped(transition.t_us);
      }
    }
    latest.trackball[0].t_us = row.tb_t_us;
    latest.trackball[0].counts_x = row.tb_counts_x;
    latest.trackball[0].counts_z = row.tb_counts_z;
    latest.trackball[1].t_us = row.tb_t_us;
    latest.trackball[1].counts_x = row.tb2_counts_x;
    latest.trackball[1].counts_z = row.tb2_counts_z;
    estimation.OnTrackballs(latest, &estimate);
    row.est_valid = estimate.valid;
    row.p_SO_est = estimate.p_SO;
    row.p_SB_est = estimate.p_SB;
    row.gamma_SB_est_rad = estimate.yaw_SB_rad;
    row.est_slip = static_cast<int>(estimate.slip);
  }
  return out;
}

int CountEstimateDifferences(const std::vector<LogRow>& a, const std::vector<LogRow>& b,
                             size_t* first_difference) {
  int count = a.size() != b.size() ? 1 : 0;
  bool first = true;
  for (size_t i = 0; i < std::min(a.size(), b.size()); ++i) {
    const bool same = a[i].est_valid == b[i].est_valid && SameBits(a[i].p_SO_est, b[i].p_SO_est) &&
                      SameBits(a[i].p_SB_est, b[i].p_SB_est) &&
                      SameBits(a[i].gamma_SB_est_rad, b[i].gamma_SB_est_rad) &&
                      a[i].est_slip == b[i].est_slip;
    if (same) continue;
    ++count;
    if (first && first_difference != nullptr) *first_difference = i;
    first = false;
  }
  return count;
}

}  // namespace tacsim::metrics
