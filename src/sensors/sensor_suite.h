#pragma once
// All sensor models of the vehicle behind one per-tick call: ground truth in, exactly the samples
// the onboard software receives out.

#include <cstdint>

#include "core/samples.h"
#include "core/time.h"
#include "core/truth.h"
#include "sensors/attitude_filter.h"
#include "sensors/imu_sensor.h"
#include "sensors/joint_encoder_sensor.h"
#include "sensors/mocap_sensor.h"
#include "sensors/sensor_faults.h"
#include "sensors/sensor_params.h"
#include "sensors/trackball_sensor.h"

namespace tacsim::sensors {

using ::tacsim::SensorFlags;
using ::tacsim::SensorReadings;

/// Owns the two trackballs, the joint encoders, the EE and body IMUs with their attitude filters
/// and the body and wall motion capture, built from SensorParams, the physics rate and the run
/// seed (each model on its own StreamId, so changing one never shifts another). The sim loop calls
/// Update once per physics tick, after filling the truth of that tick.
class SensorSuite {
 public:
  /// Throws std::invalid_argument on bad parameters (e.g. a rate that does not divide the physics
  /// rate); allocates everything here.
  SensorSuite(const SensorParams& params, int64_t physics_rate_hz, uint64_t seed);

  /// Back to the just-constructed state (all streams restarted, filters uninitialised).
  void Reset();

  /// Advances every model by one physics tick. Allocation-free.
  void Update(const Truth& truth, Tick tick);
  void Update(const Truth& truth, Tick tick, const SensorFaults& faults);

  /// Rotary-encoder zero at the current angle (call at take-off).
  void ZeroRotary(const Truth& truth) { joints_.ZeroRotary(truth); }
  /// The trackball driver's setZero service on both balls.
  void ZeroTrackballs();

  /// Newest samples, and which of them are new this tick / have arrived at least once.
  const SensorReadings& latest() const { return latest_; }
  const SensorFlags& updated() const { return updated_; }
  const SensorFlags& received() const { return received_; }

  /// The models, e.g. for their schedules (rate()) and resolutions.
  const TrackballSensor& trackball_sensor(int index) const { return trackballs_[index]; }
  const JointEncoderSensor& joint_sensor() const { return joints_; }
  const ImuSensor& ee_imu_sensor() const { return ee_imu_; }
  const ImuSensor& body_imu_sensor() const { return body_imu_; }
  const MocapSensor& mocap_body_sensor() const { return mocap_body_; }
  const MocapSensor& mocap_wall_sensor() const { return mocap_wall_; }

 private:
  TrackballSensor trackballs_[2];
  JointEncoderSensor joints_;
  ImuSensor ee_imu_;
  ImuSensor body_imu_;
  AttitudeFilter ee_filter_;
  AttitudeFilter body_filter_;
  MocapSensor mocap_body_;
  MocapSensor mocap_wall_;

  SensorReadings latest_;
  SensorFlags updated_;
  SensorFlags received_;
};

}  // namespace tacsim::sensors
