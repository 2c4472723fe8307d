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
# zeroed at take-off). The rest angle is also an error of the wall frame fixed at contact, so
# the path drifts off the wall by sin(offset) per metre: +-1 deg keeps the distance PID in
# contact over 1 m (README, "The paper campaign")
randomize: {wall_yaw_deg: 1.0, initial_yaw_deg: 2.0, friction: 0.1, hinge_rest_deg: 1.0}
mission:
  # the approach flies wherever the vehicle stood (the heading jitter reaches the wall), as the
  # hand-placed take-offs of the paper's flights
  approach_heading: takeoff
  # and presses on at whatever angle the plate met the wall (the paper's approach; the approach
  # turn would also catch set 3's first-touch swing past 20 deg)
  approach_turn_deg: 0
  alignment: true
  distance_control: true
  trajectory: {type: line, speed_mps: 0.1, length_m: 1.0, direction_deg: 0}
# sensor models matching the paper's hardware (the authors' hardware: trackballs 20 Hz at 425 counts/rev, joint encoders 25 Hz, motion capture 120 Hz); scale_factor 1/1.04 makes the
# raw odometry ~4 % short, which the calibration (k = 1.04 k0) recovers (P:202)
sensors:
  trackball: {scale_factor: 0.9615, travel_noise_m_per_sqrtm: 0.002}
  encoders: {rotary_noise_counts: 0.5, pot_noise_lsb: 0.5}
  # EE IMU of the BNO055/ICM-20948 class: gyro 0.015 deg/s/sqrt(Hz), accel 200 ug/sqrt(Hz)
  ee_imu: {gyro_noise_density: 2.6e-4, accel_noise_density: 2.0e-3}
  body_imu: {gyro_noise_density: 5.0e-5, accel_noise_density: 7.0e-4}
  mocap: {position_noise_m: 0.0003, angle_noise_deg: 0.05}
faults:
  - {type: encoder_read_failure, probability: 0.01}
  # large initial angle: many phases of weak contact and slip (P:246, Table II coverage 60 %):
  # 3.6 s of the 10 s path with the sensing ball sliding (severity 0.8: not functional), counted
  # from the path start
  - {type: slip, anchor: path_start, start_s: 0.0, end_s: 1.4, severity: 0.8}
  - {type: slip, anchor: path_start, start_s: 3.5, end_s: 4.9, severity: 0.8}
  - {type: slip, anchor: path_start, start_s: 8.5, end_s: 9.3, severity: 0.8}
