# Dropped trackball messages: whole 20 Hz samples are lost in transport with `probability`. The
# driver publishes cumulative counts, so the next sample carries the distance: almost nothing is
# lost (compare tick_loss.yaml), only rows of the log are missing.
name: fault_sample_drop
seed: 1
duration_s: 60
mission:
  trajectory: {type: line, speed_mps: 0.1, length_m: 0.6}
faults:
  - {type: sample_drop, probability: 0.1}  # per trackball sample, whole run
# regression bands: cumulative counts, so the next sample carries the distance: the odometry
# loses almost nothing (the contrast to tick_loss)
expect:
  on_track_pct: {band: 3, min_length_m: 0.1}
  coverage_pct: {min: 95}
  # the fault's own effect: the in-contact log rows (one per received sample) are ~10 % fewer.
  # Measured (seed 1): 130 with the fault, 141 without it; max 136 fails the fault-free flight
  # (binomial spread of the drops at n = 141, p = 0.1: +-3.6 rows), min 120 an over-drop
  yaw_error_deg_n: {min: 120, max: 136}
