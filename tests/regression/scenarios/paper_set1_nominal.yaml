# Regression (nominal): the geometry, mission, randomization and sensor noise of
# scenarios/paper/set1_line_0deg.yaml without its faults, 2 trials, with the paper's calibration
# (k = 1.04 k0 undoes the trackball's 1/1.04 scale factor; 3-sample median). Bands of
# targets: on-track p10/p90 within +-5 %, off-track within +-2.5 %, coverage >= 90 %, at the
# segment lengths 0.1-1 m (0.05 m segments are 10 log rows: quantisation and the median's lag
# dominate them). The ground truth is exact here (no motion-capture noise): the bands test the
# odometry, not the reference. With the campaign's 0.3 mm / 0.05 deg mocap noise the slow
# alignment phase adds false true-path length and the on-track p90 reads 6-12 % (measured).
name: regression_set1_nominal
seed: 101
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
  trajectory: {type: line, speed_mps: 0.1, length_m: 1.0, direction_deg: 0}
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
faults: []
expect:
  # one run of 40 (20 batches, seed 11400) covers 89.0 % (90.0 % against the physical truth):
  # the floors sit 2 points below those
  coverage_pct: {min: 87}
  on_track_pct: {band: 5, min_length_m: 0.1}
  off_track_pct: {band: 2.5, min_length_m: 0.1}
  yaw_error_deg_mean: {band: 3}
  # every in-contact sample: the estimate -theta follows the true yaw within ~1.2 deg (measured)
  yaw_error_deg_min: {min: -4}
  yaw_error_deg_max: {max: 4}
  # the same scores against the simulation's contact-point truth (metrics.json physical_truth:
  # the simulated ball tip and wall, no mocap noise); measured on the regression seeds: coverage
  # 100 %, |yaw error mean| <= 0.97 deg, yaw error std <= 0.06 deg
  physical_truth.coverage_pct: {min: 88}
  physical_truth.on_track_pct: {band: 5, min_length_m: 0.1}
  physical_truth.off_track_pct: {band: 2.5, min_length_m: 0.1}
  physical_truth.yaw_error_deg_mean: {band: 2}
  physical_truth.yaw_error_deg_std: {max: 0.2}
# Pooled bands, checked by `tacsim check` on the batch folder: the median on- and
# off-track error at 0.1, 0.25 and 0.5 m over the segments of all trials, the mean coverage and
# the mean of the per-run yaw error means. Each bound is the range measured over 20 batches of
# this file's trials (scripts/band-spread: the file's own seeds and seed bases 10100..11900)
# widened by 0.4 point (coverage 2 points below the lowest; yaw +-2 deg, measured within
# +-0.96 deg: the +-1 deg hinge rest jitter). docs/testing.md. Re-measured
# 2026-12-20 on the isotropic bearing.
expect_batch:
  coverage_pct: {min: 93}  # measured 95.0-100.0
  yaw_error_deg_mean: {band: 2}  # measured -0.73..0.95
  on_track_pct@0.1.p50: {min: -0.4, max: 1.2}  # measured 0.05..0.80
  on_track_pct@0.25.p50: {min: -0.2, max: 2}  # measured 0.20..1.57
  on_track_pct@0.5.p50: {min: 0, max: 1.8}  # measured 0.50..1.35
  off_track_pct@0.1.p50: {min: -0.9, max: 0.7}  # measured -0.43..0.30
  off_track_pct@0.25.p50: {min: -0.8, max: 0.9}  # measured -0.30..0.48
  off_track_pct@0.5.p50: {min: -0.8, max: 0.9}  # measured -0.33..0.47
