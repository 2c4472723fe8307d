# Table II set 3: line on a +15 deg wall (large initial angle), alignment and distance control,
# 4 trials.
name: set3_line_15deg
paper_set: set3
seed: 301
trials: 4
duration_s: 120
wall: {yaw_deg: 15, position_m: [0.0, 2.0], friction: 0.8}
# per-trial variation drawn from the seed: wall angle, take-off heading, friction and the angle
# the unsprung revolute joint rests at on the ground (a constant theta offset: the encoder is
# zeroed at take-off)
randomize: {wall_yaw_deg: 1.0, initial_yaw_deg: 2.0, friction: 0.1, hinge_rest_deg: 5}
mission:
  alignment: true
  distance_control: true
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
  - {type: encoder_read_failure, probability: 0.01}
  # large initial angle: many phases of weak contact and slip (P:246, Table II coverage 60 %)
  - {type: slip, start_s: 18.0, end_s: 21.0, severity: 0.8}
  - {type: slip, start_s: 23.0, end_s: 24.5, severity: 0.8}
  - {type: slip, start_s: 27.0, end_s: 29.0, severity: 0.8}
