# Regression: paper set 5's nominal regression flight (paper_set5_nominal.yaml, the
# same seeds) flown with mission.feedback: tactile, motion capture dropped from the first contact
# on. Bands: the mission completes, the odometry scores as with the mocap feedback, the true TCP
# follows the commanded wall path and the fed position's error at the path end stays small
# (measured values beside each band; docs/results/contact-based-flight.md).
name: regression_set5_tactile
seed: 501
trials: 2
duration_s: 90
wall: {yaw_deg: 0, position_m: [0.0, 2.0], friction: 0.8}
# per-trial variation drawn from the seed: wall angle, take-off heading, friction and the angle
# the unsprung revolute joint rests at on the ground (a constant theta offset: the encoder is
# zeroed at take-off). The rest angle is also an error of the wall frame fixed at contact, so
# the path drifts off the wall by sin(offset) per metre: +-1 deg keeps the distance PID in
# contact over 1 m (docs/results/paper-campaign.md)
randomize: {wall_yaw_deg: 2.0, initial_yaw_deg: 4.0, friction: 0.1, hinge_rest_deg: 1.0}
mission:
  feedback: tactile
  # the approach flies wherever the vehicle stood (the heading jitter reaches the wall), as the
  # hand-placed take-offs of the paper's flights
  approach_heading: takeoff
  # and presses on at whatever angle the plate met the wall (the paper's approach; the approach
  # turn would also catch set 3's first-touch swing past 20 deg)
  approach_turn_deg: 0
  alignment: false
  distance_control: false
  # without distance control only the setpoint depth behind the wall holds the contact (the
  # authors' blind planners fly a fixed point behind the wall): 5 cm keeps the
  # spring compressed over the path despite the +-1 deg wall-frame error (2 cm loses it on some)
  approach_depth_m: 0.05
  trajectory: {type: sine, speed_mps: 0.1, length_m: 1.0, amplitude_m: 0.2, wavelength_m: 1.0}
# sensor models matching the paper's hardware (the authors' hardware: trackballs 20 Hz at 425 counts/rev, joint encoders 25 Hz, motion capture 120 Hz); scale_factor 1/1.04 makes the
# raw odometry ~4 % short, which the calibration (k = 1.04 k0) recovers (P:202)
sensors:
  trackball: {scale_factor: 0.9615, travel_noise_m_per_sqrtm: 0.002}
  encoders: {rotary_noise_counts: 0.5, pot_noise_lsb: 0.5}
  # EE IMU of the BNO055/ICM-20948 class: gyro 0.015 deg/s/sqrt(Hz), accel 200 ug/sqrt(Hz)
  ee_imu: {gyro_noise_density: 2.6e-4, accel_noise_density: 2.0e-3}
  body_imu: {gyro_noise_density: 5.0e-5, accel_noise_density: 7.0e-4}
  mocap: {position_noise_m: 0.0, angle_noise_deg: 0.0}
estimator: {k_scale: 1.04, median_window: 3}
# motion capture stops reaching the vehicle at the first stable contact, for the rest of the
# flight (the log's ground truth still records it): the tactile feedback must not need it
faults:
  - {type: mocap_dropout, anchor: contact, start_s: 0.0}
expect:
  # bands from 20 seeds (501-520, 2026-12-17) plus a margin of about 1 point: coverage 100 % in
  # 18, 92.8 and 82.4 % in two (a stretch of the sine's turn with the spring below 1 mm)
  coverage_pct: {min: 75}
  # the sine's path speed swings 0.10-0.16 m/s, and the few long segments of a 1.35 m path make
  # a run's percentiles move with the cutting: on-track up to 6.7 % at 0.1 m, 5.4 % at 0.2 m,
  # 4.7 % at 0.25-0.3 m, 4.0 % from 0.5 m
  on_track_pct: {band: 5, min_length_m: 0.5}
  on_track_pct@0.1: {band: 8}
  on_track_pct@0.2: {band: 6.5}
  on_track_pct@0.25: {band: 6}
  on_track_pct@0.3: {band: 6}
  # the sine turns within a segment, so the chord angle also takes up along-track error:
  # off-track up to 5.1 % at 0.1 m, 3.9 % at 0.2 m, 3.7 % at 0.25-0.3 m, 2.7 % from 0.5 m
  off_track_pct: {band: 3.5, min_length_m: 0.5}
  off_track_pct@0.1: {band: 6.5}
  off_track_pct@0.2: {band: 5}
  off_track_pct@0.25: {band: 5}
  off_track_pct@0.3: {band: 5}
  yaw_error_deg_mean: {band: 3}
  # every in-contact sample: the estimate -theta follows the true yaw within ~1.2 deg (measured)
  yaw_error_deg_min: {min: -4}
  yaw_error_deg_max: {max: 4}
  # the same scores against the simulation's contact-point truth (metrics.json physical_truth:
  # the simulated ball tip and wall, no mocap noise); measured on the same 20 seeds: the same
  # extremes within 0.05 point, yaw error std <= 0.06 deg
  physical_truth.coverage_pct: {min: 75}
  physical_truth.on_track_pct: {band: 5, min_length_m: 0.5}
  physical_truth.on_track_pct@0.1: {band: 8}
  physical_truth.on_track_pct@0.2: {band: 6.5}
  physical_truth.on_track_pct@0.25: {band: 6}
  physical_truth.on_track_pct@0.3: {band: 6}
  physical_truth.off_track_pct: {band: 3.5, min_length_m: 0.5}
  physical_truth.off_track_pct@0.1: {band: 6.5}
  physical_truth.off_track_pct@0.2: {band: 5}
  physical_truth.off_track_pct@0.25: {band: 5}
  physical_truth.off_track_pct@0.3: {band: 5}
  physical_truth.yaw_error_deg_mean: {band: 2}
  physical_truth.yaw_error_deg_std: {max: 0.2}
  # targets: the true TCP on the commanded wall path within 2 cm RMS over the path
  # (measured 13.7-19.6 mm on seeds 501-504; 5.7-11.0 mm with the mocap feedback), and the
  # fed body position at the path end within 2 cm of the truth (measured 12.0-13.9 mm, 0.94-1.19
  # times the odometry's own error: the filter adds little)
  tcp_tracking_rms_m: {max: 0.02}
  feedback_body_error_final_m: {max: 0.02}
