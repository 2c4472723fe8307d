# Dual-ball side-by-side (README.md here): slip on the X19 only, severity 0.3 from 1.0 s to 9.0 s
# of the path, on a 0 deg wall at 0.1 m/s (line); the paper's sensor models and calibration.
name: dual_slip_line0_sev03
seed: 301
trials: 3
duration_s: 90
wall: {yaw_deg: 0, position_m: [0.0, 2.0], friction: 0.8}
randomize: {wall_yaw_deg: 1.0, initial_yaw_deg: 2.0, friction: 0.1, hinge_rest_deg: 0.5}
mission:
  approach_heading: takeoff
  approach_turn_deg: 0
  alignment: true
  distance_control: true
  trajectory: {type: line, speed_mps: 0.1, length_m: 1.0, direction_deg: 0}
sensors:
  trackball: {scale_factor: 0.9615, travel_noise_m_per_sqrtm: 0.002}
  encoders: {rotary_noise_counts: 0.5, pot_noise_lsb: 0.5}
  ee_imu: {gyro_noise_density: 2.6e-4, accel_noise_density: 2.0e-3}
  body_imu: {gyro_noise_density: 5.0e-5, accel_noise_density: 7.0e-4}
  mocap: {position_noise_m: 0.0, angle_noise_deg: 0.0}
estimator: {k_scale: 1.04, median_window: 3}
faults:
  - {type: slip, anchor: path_start, start_s: 1.0, end_s: 9.0, severity: 0.3, ball: x19}
