# On-track error and coverage against wall friction and the pressing force: does pressing harder
# (a deeper distance setpoint, k |d_setpoint| = 1-3 N on the 500 N/m springs) keep the trackball
# rolling on a slippery wall (below 0.2 the balls slide, docs/faults.md)? Set 2's line without
# its fault windows, without its friction jitter and with a true trackball scale (scale_factor 1: the on-track error is the
# odometry's own, not the paper hardware's 4 % short scale); the metric is the on-track p90 at
# 0.1 m (the paper's +-5 % band); `--metric coverage_pct` maps the contact.
#   tacsim sweep scenarios/sweeps/friction_force.yaml -j 2
name: friction_force
base: ../paper/set2_line_0deg.yaml
trials: 2
set: {faults: [], sensors.trackball.scale_factor: 1.0, randomize.friction: 0.0}
metric: on_track_0.1_p90
axes:
  wall.friction: [0.05, 0.1, 0.2, 0.8]
  mission.d_setpoint_m: [-0.002, -0.004, -0.006]
