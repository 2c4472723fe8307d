#pragma once
// Tuning of the tactile-inertial state estimator (the scenario's `estimator.inertial:` section),
// used with mission.feedback: tactile. Defaults and their reasons:
// docs/results/contact-based-flight.md "Contact-based flight control". The fields are documented
// by their Visit strings (`tacsim keys`).

namespace tacsim::estimator {

struct TactileInertialParams {
  double accel_noise_mps2_per_sqrthz = 0.05;
  double accel_bias_walk_mps3_per_sqrthz = 0.005;
  double wall_fix_noise_m = 0.002;
  double normal_fix_noise_m = 0.001;
  double pressed_d_m = 0.0002;
  double yaw_time_constant_s = 1.0;
  double joint_gate_deg = 5.0;
  double hold_s = 10.0;

  template <typename A>
  void Serialize(A* a) {
    a->Visit("accel_noise_mps2_per_sqrthz", &accel_noise_mps2_per_sqrthz,
             "prediction acceleration white noise: the body IMU's noise, the attitude filter's "
             "tilt error times g, the motor lag's unmodelled jerk [m/s^2/sqrt(Hz)]");
    a->Visit("accel_bias_walk_mps3_per_sqrthz", &accel_bias_walk_mps3_per_sqrthz,
             "acceleration bias random walk, in the wall frame (it also absorbs a slowly "
             "changing tilt error of the attitude filter) [m/s^3/sqrt(Hz)]");
    a->Visit("wall_fix_noise_m", &wall_fix_noise_m,
             "1 sigma of the odometry's body position along the wall (x_S, z_S) per trackball "
             "sample [m]");
    a->Visit("normal_fix_noise_m", &normal_fix_noise_m,
             "1 sigma of the wall-normal body position from the joints (d, theta) per joint "
             "sample [m]");
    a->Visit("pressed_d_m", &pressed_d_m,
             "fixes only while the linear joint is compressed by more than this (d < -value): far "
             "below epsilon_JS (the plate presses only 0.4-0.9 mm aligning on a 20 deg wall), "
             "far above the potentiometer noise (0.03 mm) [m]");
    a->Visit("yaw_time_constant_s", &yaw_time_constant_s,
             "time constant of the heading correction toward wall yaw - theta [s]");
    a->Visit("joint_gate_deg", &joint_gate_deg,
             "joint samples whose heading is off the estimate by more than this are not used (a "
             "failed servo read jumps theta by 14.6 deg) [deg]");
    a->Visit("hold_s", &hold_s,
             "longest time without a tactile fix at the wall (contact, alignment, path, lost "
             "contact) before the feedback is lost and the run fails; 10 s covers a re-approach "
             "after a push-off (7.8 s on scenarios/faults/contact_loss_tactile) [s]");
  }
};

}  // namespace tacsim::estimator
