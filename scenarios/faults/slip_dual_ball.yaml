# Slip with the dual-ball estimator: scenarios/faults/slip.yaml (the sensing ball X19
# slides for half of every 0.2 s over 4 s of the path) with estimator.fusion: dual_ball. The
# second ball (X13) keeps rolling; the slip detector compares the two every trackball sample and
# the odometry takes the X13's increment where the X19 read clearly less. The paper estimator on
# the same flight reads 0.40 m of the 0.60 m path (on-track p50 at 0.1 m +45 %); this one reads
# the whole path (docs/results/dual-ball-and-tilt.md, measured).
name: fault_slip_dual_ball
seed: 1
duration_s: 60
mission:
  trajectory: {type: line, speed_mps: 0.1, length_m: 0.6}
estimator: {fusion: dual_ball}
faults:
  - {type: slip, anchor: path_start, start_s: 1.0, end_s: 5.0, severity: 0.5, ball: x19}
# regression bands (`tacsim check`, ctest -L regression): the fusion must recover the travel the
# X19 lost (slip.yaml reads on-track p50 >= 20 % at 0.5 m and <= 0.5 m of odometry) and the flag
# must match the contact truth (measured 1.0 / 1.0 on this flight)
expect:
  on_track_pct@0.1: {band: 3}
  on_track_pct@0.5: {band: 2}
  path_length_odom_m: {min: 0.58, max: 0.62}
  slip_precision: {min: 0.9}
  slip_recall: {min: 0.9}
