# Slip: the sensing ball slides instead of rolling for 4 s of the path. Done in the physics: the
# ball's sliding friction drops to 0.05 and its bearing damping rises (calibrated table in
# src/faults/slip_calibration.cc), so the odometry loses `severity` of the travel in the window
# (calibrated at 0.1 m/s) and comes out short: a positive on-track error.
name: fault_slip
seed: 1
duration_s: 60
mission:
  trajectory: {type: line, speed_mps: 0.1, length_m: 0.6}
faults:
  # FOLLOW starts at ~17.7 s on this path; severity = share of motion lost
  - {type: slip, start_s: 18.7, end_s: 22.7, severity: 0.5}
