#pragma once
// Tuning of the tactile-inertial state estimator (the scenario's `estimator.inertial:` section),
// used with mission.feedback: tactile. Defaults and their reasons:
// docs/results/contact-based-flight.md "Contact-based flight control".

namespace tacsim::estimator {

struct TactileInertialParams {
  /// White acceleration noise of the prediction: the body IMU's noise, the attitude filter's tilt
  /// error times g and the motor lag's unmodelled jerk [m/s^2/sqrt(Hz)]
  double accel_noise_mps2_per_sqrthz = 0.05;
  /// Random walk of the acceleration bias (in the wall frame: it also absorbs a slowly changing
  /// tilt error of the attitude filter) [m/s^3/sqrt(Hz)]
  double accel_bias_walk_mps3_per_sqrthz = 0.005;
  /// 1 sigma of the odometry's body position along the wall (x_S, z_S) per trackball sample [m]
  double wall_fix_noise_m = 0.002;
  /// 1 sigma of the wall-normal body position from the joints (d, theta) per joint sample [m]
  double normal_fix_noise_m = 0.001;
  /// The TCP counts as on the wall (a fix may be taken) while the linear joint is compressed by
  /// more than this: d < -pressed_d_m. Far below the mission's contact threshold epsilon_JS
  /// (1 mm; the plate presses only 0.4-0.9 mm while aligning on a 20 deg wall) and far above the
  /// potentiometer's noise (0.03 mm); a ball off the wall reads d >= 0 [m]
  double pressed_d_m = 0.0002;
  /// Time constant of the heading correction toward yaw_WS - theta [s]
  double yaw_time_constant_s = 1.0;
  /// A joint sample whose heading disagrees with the estimate by more than this is not used (a
  /// failed servo read jumps theta by 14.6 deg, the authors' joint-encoder firmware) [deg]
  double joint_gate_deg = 5.0;
  /// Longest time without a tactile fix while the mission is at the wall (contact, alignment,
  /// path, lost contact): beyond it the position feedback is lost and the run fails. 10 s covers
  /// a re-approach after a push-off (measured: 7.8 s blind on
  /// scenarios/faults/contact_loss_tactile) [s]
  double hold_s = 10.0;

  template <typename A>
  void Serialize(A* a) {
    a->Visit("accel_noise_mps2_per_sqrthz", &accel_noise_mps2_per_sqrthz,
             "prediction acceleration white noise [m/s^2/sqrt(Hz)]");
    a->Visit("accel_bias_walk_mps3_per_sqrthz", &accel_bias_walk_mps3_per_sqrthz,
             "acceleration bias random walk [m/s^3/sqrt(Hz)]");
    a->Visit("wall_fix_noise_m", &wall_fix_noise_m,
             "1 sigma of the odometry's body position along the wall per sample [m]");
    a->Visit("normal_fix_noise_m", &normal_fix_noise_m,
             "1 sigma of the wall-normal body position from the joints per sample [m]");
    a->Visit("pressed_d_m", &pressed_d_m,
             "fixes only while the linear joint is compressed by more than this (d < -value) [m]");
    a->Visit("yaw_time_constant_s", &yaw_time_constant_s,
             "time constant of the heading correction toward wall yaw - theta [s]");
    a->Visit(
        "joint_gate_deg", &joint_gate_deg,
        "joint samples whose heading is off the estimate by more than this are not used [deg]");
    a->Visit("hold_s", &hold_s,
             "longest time on the IMU alone at the wall before the feedback is lost [s]");
  }
};

}  // namespace tacsim::estimator
