#include "sensors/sensor_suite.h"

namespace tacsim::sensors {
namespace {

void Mark(bool fresh, bool* updated, bool* received) {
  *updated = fresh;
  *received = *received || fresh;
}

struct ImuFresh {
  bool imu = false;
  bool attitude = false;
};

// an IMU's sample and the attitude its filter makes of it (with the heading-bias fault)
ImuFresh UpdateImu(const Truth& truth, Tick tick, const ImuFaults& faults, ImuSensor* imu,
                   AttitudeFilter* filter, ImuSample* sample, AttitudeSample* attitude) {
  ImuFresh fresh;
  fresh.imu = imu->Update(truth, tick, sample, faults);
  if (fresh.imu) {
    fresh.attitude = filter->Update(*sample, attitude);
    if (fresh.attitude) ApplyPhiBias(faults.phi_bias_rad, attitude);
  }
  return fresh;
}

}  // namespace

SensorSuite::SensorSuite(const SensorParams& params, int64_t physics_rate_hz, uint64_t seed)
    : trackballs_{TrackballSensor(params.trackball, 0, physics_rate_hz, seed),
                  TrackballSensor(params.trackball, 1, physics_rate_hz, seed)},
      joints_(params.encoders, physics_rate_hz, seed),
      ee_imu_(params.ee_imu, ImuSite::kEndEffector, physics_rate_hz, seed),
      body_imu_(params.body_imu, ImuSite::kBody, physics_rate_hz, seed),
      ee_filter_(params.ee_imu),
      body_filter_(params.body_imu),
      mocap_body_(params.mocap, MocapTarget::kBody, physics_rate_hz, seed),
      mocap_wall_(params.mocap, MocapTarget::kWall, physics_rate_hz, seed) {}

void SensorSuite::Reset() {
  for (TrackballSensor& trackball : trackballs_) trackball.Reset();
  joints_.Reset();
  ee_imu_.Reset();
  body_imu_.Reset();
  ee_filter_.Reset();
  body_filter_.Reset();
  mocap_body_.Reset();
  mocap_wall_.Reset();
  latest_ = SensorReadings{};
  updated_ = SensorFlags{};
  received_ = SensorFlags{};
}

void SensorSuite::ZeroTrackballs() {
  for (TrackballSensor& trackball : trackballs_) trackball.ZeroCounts();
}

void SensorSuite::Update(const Truth& truth, Tick tick) { Update(truth, tick, SensorFaults{}); }

void SensorSuite::Update(const Truth& truth, Tick tick, const SensorFaults& faults) {
  for (int i = 0; i < 2; ++i) {
    Mark(trackballs_[i].Update(truth, tick, &latest_.trackball[i], faults.trackball[i]),
         &updated_.trackball[i], &received_.trackball[i]);
  }
  Mark(joints_.Update(truth, tick, &latest_.joints, faults.joints), &updated_.joints,
       &received_.joints);

  const ImuFresh ee = UpdateImu(truth, tick, faults.ee_imu, &ee_imu_, &ee_filter_, &latest_.ee_imu,
                                &latest_.ee_attitude);
  Mark(ee.imu, &updated_.ee_imu, &received_.ee_imu);
  Mark(ee.attitude, &updated_.ee_attitude, &received_.ee_attitude);

  const ImuFresh body = UpdateImu(truth, tick, faults.body_imu, &body_imu_, &body_filter_,
                                  &latest_.body_imu, &latest_.body_attitude);
  Mark(body.imu, &updated_.body_imu, &received_.body_imu);
  Mark(body.attitude, &updated_.body_attitude, &received_.body_attitude);

  Mark(mocap_body_.Update(truth, tick, &latest_.mocap_body, faults.mocap_body),
       &updated_.mocap_body, &received_.mocap_body);
  Mark(mocap_wall_.Update(truth, tick, &latest_.mocap_wall, faults.mocap_wall),
       &updated_.mocap_wall, &received_.mocap_wall);
}

}  // namespace tacsim::sensors
