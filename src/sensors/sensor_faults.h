#pragma once
// Fault hooks: per-tick inputs through which the fault library (src/faults) acts on the sensor
// models. The fault library owns the schedule and the randomness (its own streams); the sensors
// only apply what they are told, so a default-constructed value means "nominal". Plain data, no
// allocation.

namespace tacsim::sensors {

/// Per-tick trackball fault input.
struct TrackballFaults {
  /// Multiplies this physics step's surface travel before it is accumulated and quantised, so a
  /// lost share is never carried: 0 = the increment is lost (tick loss), 1 - severity = partial
  /// slip seen by the sensor, 1 + e = a scale error e. 1 = nominal.
  double increment_scale = 1.0;
  /// Suppresses a sample that would be published at this tick. The counts keep accumulating, so
  /// with cumulative counts the next sample carries them (harmless except for latency).
  bool drop_sample = false;
};

/// Per-tick Teensy joint-message fault input (only read at publish ticks).
struct JointFaults {
  /// The rotary read of this message fails and returns raw 0 (the authors' joint-encoder firmware):
  /// with the firmware zero 3930 that reads +14.59 deg, and the finite-difference velocity spikes
  /// accordingly.
  bool rotary_read_failure = false;
  /// The message is lost in transport. The Teensy still updated its velocity state.
  bool drop_sample = false;
};

/// Per-tick IMU fault input.
struct ImuFaults {
  /// The IMU sample is lost before the attitude filter (the filter bridges the gap by timestamp).
  bool drop_sample = false;
  /// Constant offset added to the attitude output's phi (rotation about the sensor y axis); q_WI is
  /// rotated consistently (sensor_bias fault) [rad].
  double phi_bias_rad = 0.0;
};

/// Per-tick motion-capture fault input.
struct MocapFaults {
  /// Samples that would become visible at this tick are lost.
  bool drop_sample = false;
  /// The motion-capture system records the sample (the log's ground truth keeps it), but the
  /// link to the vehicle is down: nothing reaches the onboard software (mocap_dropout). Read by
  /// the simulation, not by the sensor model.
  bool link_down = false;
};

/// All fault inputs of one tick, for SensorSuite::Update.
struct SensorFaults {
  TrackballFaults trackball[2];  ///< [0] X19 sensing ball, [1] X13 second ball
  JointFaults joints;
  ImuFaults ee_imu;
  ImuFaults body_imu;
  MocapFaults mocap_body;
  MocapFaults mocap_wall;
};

}  // namespace tacsim::sensors
