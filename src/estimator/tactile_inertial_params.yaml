# The schema of "estimator/tactile_inertial_params.h": each field once (key, type, default, doc).
# tacsim_param_gen (tools/param_gen; the format at the top of param_gen.cc) writes that header
# into the build tree at build time (docs/architecture.md, "Configuration").
namespace: tacsim::estimator
doc: "Tuning of the tactile-inertial state estimator (the scenario's `estimator.inertial:`
  section), used with mission.feedback: tactile. Defaults and their reasons:
  docs/results/contact-based-flight.md \"Contact-based flight control\"."
structs:
  - name: TactileInertialParams
    fields:
      - key: accel_noise_mps2_per_sqrthz
        type: double
        default: 0.05
        doc: "prediction acceleration white noise: the body IMU's noise, the attitude filter's tilt
          error times g, the motor lag's unmodelled jerk [m/s^2/sqrt(Hz)]"
      - key: accel_bias_walk_mps3_per_sqrthz
        type: double
        default: 0.005
        doc: "acceleration bias random walk, in the wall frame (it also absorbs a slowly changing
          tilt error of the attitude filter) [m/s^3/sqrt(Hz)]"
      - key: wall_fix_noise_m
        type: double
        default: 0.002
        doc: "1 sigma of the odometry's body position along the wall (x_S, z_S) per trackball
          sample [m]"
      - key: normal_fix_noise_m
        type: double
        default: 0.001
        doc: "1 sigma of the wall-normal body position from the joints (d, theta) per joint sample
          [m]"
      - key: pressed_d_m
        type: double
        default: 0.0002
        doc: "fixes only while the linear joint is compressed by more than this (d < -value): far
          below epsilon_JS (the plate presses only 0.4-0.9 mm aligning on a 20 deg wall), far above
          the potentiometer noise (0.03 mm) [m]"
      - key: yaw_time_constant_s
        type: double
        default: 1.0
        doc: "time constant of the heading correction toward wall yaw - theta [s]"
      - key: joint_gate_deg
        type: double
        default: 5.0
        doc: "joint samples whose heading is off the estimate by more than this are not used (a
          failed servo read jumps theta by 14.6 deg) [deg]"
      - key: hold_s
        type: double
        default: 10.0
        doc: "longest time without a tactile fix at the wall (contact, alignment, path, lost
          contact) before the feedback is lost and the run fails; 10 s covers a re-approach after a
          push-off (7.8 s on scenarios/faults/contact_loss_tactile) [s]"
