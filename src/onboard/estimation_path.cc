#include "onboard/estimation_path.h"

#include "core/test_defect.h"

namespace tacsim::onboard {

EstimationPath::EstimationPath(const estimator::EstimatorParams& params) : odometry_(params) {}

void EstimationPath::OnSamples(const SensorReadings& latest, const SensorFlags& fresh) noexcept {
  if (fresh.joints) {
    if (core::TestDefectActive(core::TestDefect::kThetaSign)) {
      // a test build's defect: theta reaches eqs 1 and 5 (the odometry only) with the wrong sign
      JointSample flipped = latest.joints;
      flipped.theta_rad = -flipped.theta_rad;
      flipped.theta_vel_radps = -flipped.theta_vel_radps;
      odometry_.OnJoints(flipped);
    } else {
      odometry_.OnJoints(latest.joints);
    }
  }
  if (fresh.ee_attitude) odometry_.OnEeAttitude(latest.ee_attitude);
  if (fresh.body_attitude) odometry_.OnBodyAttitude(latest.body_attitude);
}

void EstimationPath::OnContactStarted(int64_t t_us) noexcept { odometry_.StartContact(t_us); }

void EstimationPath::OnContactStopped(int64_t t_us) noexcept { odometry_.StopContact(t_us); }

bool EstimationPath::OnTrackballs(const SensorReadings& latest,
                                  estimator::EstimatorOutput* estimate) noexcept {
  return odometry_.OnTrackballs(latest.trackball[0], latest.trackball[1], estimate);
}

}  // namespace tacsim::onboard
