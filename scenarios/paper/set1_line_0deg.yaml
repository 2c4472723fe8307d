# Table II set 1: line on a 0 deg wall, alignment and distance control NOT enabled (fixed yaw,
# no PID), 7 trials.
name: set1_line_0deg
paper_set: set1
seed: 101
trials: 7
duration_s: 90
wall: {yaw_deg: 0, position_m: [0.0, 2.0], friction: 0.8}
# per-trial variation drawn from the seed: wall angle, take-off heading, friction and the angle
# the unsprung revolute joint rests at on the ground (a constant theta offset: the encoder is
# zeroed at take-off)
randomize: {wall_yaw_deg: 2.0, initial_yaw_deg: 4.0, friction: 0.1, hinge_rest_deg: 5}
mission:
  alignment: false
  distance_control: false
  trajectory: {type: line, speed_mps: 0.1, length_m: 1.0, direction_deg: 0}
# sensor models matching the paper's hardware (system-spec section 2); scale_factor 1/1.04 makes the
# raw odometry ~4 % short, which the calibration (k = 1.04 k0) recovers (P:202)
sensors:
  trackball: {scale_factor: 0.9615, travel_noise_m_per_sqrtm: 0.002}
  encoders: {rotary_noise_counts: 0.5, pot_noise_lsb: 0.5}
  # ee_imu noise left at 0 for now: the blow-up seen with it (the attitude filter started from
  # the free-fall sample at t = 0) is fixed, but the campaign has not been re-measured with it
  body_imu: {gyro_noise_density: 5.0e-5, accel_noise_density: 7.0e-4}
  mocap: {position_noise_m: 0.0003, angle_noise_deg: 0.05}
faults:
  # the servo read fails now and then (raw 0 -> theta +14.59 deg, system-spec 2.2), more often
  # around the fast axle rotation at contact (P:246)
  - {type: encoder_read_failure, probability: 0.01}
  - {type: encoder_read_failure, start_s: 15.0, end_s: 19.0, probability: 0.1}
  # slip at the beginning and the end of the path (P:246), mild: coverage stays ~100 %
  - {type: slip, start_s: 17.0, end_s: 18.5, severity: 0.15}
  - {type: slip, start_s: 26.0, end_s: 28.0, severity: 0.15}
