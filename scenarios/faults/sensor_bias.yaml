# Calibration targets of the paper: a constant phi_IMU offset on the EE IMU (rotates the odometry
# by phi_bias_deg; estimator.phi_offset_deg corrects it) and a trackball scale error (lengthens the
# odometry by k_scale_error; estimator.k_scale corrects it). `tacsim calibrate` should recover
# both from this run.
name: fault_sensor_bias
seed: 1
duration_s: 60
mission:
  trajectory: {type: line, speed_mps: 0.1, length_m: 0.6}
faults:
  - {type: sensor_bias, phi_bias_deg: 2.0, k_scale_error: 0.05}   # whole run
# regression bands: k +5 % makes the odometry 5 % long (on-track -5 %), phi +2 deg turns it
# (off-track tan 2 deg = +3.5 %)
expect:
  on_track_pct.p50: {min: -7, max: -3, min_length_m: 0.1}
  off_track_pct.p50: {min: 2, max: 5, min_length_m: 0.1}
