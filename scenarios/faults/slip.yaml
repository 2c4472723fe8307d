# Slip: the sensing ball slides instead of rolling for 4 s of the path. Done in the physics: for
# `severity` of every 0.2 s the ball's contact loses its traction and its housing brakes it
# (src/faults/slip_duty_cycle.h), so the odometry loses `severity` of the travel in the window at
# any speed, wall angle or direction and comes out short: a positive on-track error. `ball: x13`
# or `both` would make the second ball (or both) slide instead.
name: fault_slip
seed: 1
duration_s: 60
mission:
  trajectory: {type: line, speed_mps: 0.1, length_m: 0.6}
faults:
  # 4 s of the 6 s path, from 1 s after it starts; severity = share of the rolling lost
  - {type: slip, anchor: path_start, start_s: 1.0, end_s: 5.0, severity: 0.5, ball: x19}
# regression bands (`tacsim check`, ctest -L regression): the odometry must come out short; the
# nominal run reads on-track ~0 % at 0.5 m, coverage 100 %, 0.6 m of odometry
expect:
  on_track_pct@0.5.p50: {min: 20}
  coverage_pct: {max: 85}
  path_length_odom_m: {max: 0.5}
