# Missed ticks (paper V): each physics step's trackball count increment is lost with
# `probability`, so the odometry is short by that share (10 % here).
name: fault_tick_loss
seed: 1
duration_s: 60
mission:
  trajectory: {type: line, speed_mps: 0.1, length_m: 0.6}
faults:
  - {type: tick_loss, probability: 0.1}   # per physics step, whole run
# regression bands: the odometry is short by the lost share (0.1 -> 10 %), coverage unaffected
expect:
  on_track_pct.p50: {min: 7, max: 13, min_length_m: 0.1}
  coverage_pct: {min: 95}
