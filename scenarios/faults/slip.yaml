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
  # 4 s of the 6 s path, from 1 s after it starts; severity = share of motion lost
  - {type: slip, anchor: path_start, start_s: 1.0, end_s: 5.0, severity: 0.5}
# regression bands (`tacsim check`, ctest -L regression): the odometry must come out short; the
# nominal run reads on-track ~0 % at 0.5 m, coverage 100 %, 0.6 m of odometry
expect:
  on_track_pct@0.5.p50: {min: 20}
  coverage_pct: {max: 85}
  path_length_odom_m: {max: 0.5}
