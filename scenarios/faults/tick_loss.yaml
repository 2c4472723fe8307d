# Missed ticks (paper V): each physics step's trackball count increment is lost with
# `probability`, so the odometry is short by that share (10 % here).
name: fault_tick_loss
seed: 1
duration_s: 60
mission:
  trajectory: {type: line, speed_mps: 0.1, length_m: 0.6}
faults:
  - {type: tick_loss, probability: 0.1}   # per physics step, whole run
