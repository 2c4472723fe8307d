# On-track error against wall friction and the pressing force: does pressing harder (a deeper
# distance setpoint, k |d_setpoint| = 1-3 N on the 500 N/m springs) keep the trackball rolling on
# a slippery wall? Set 2's line without its fault windows; the metric is the on-track p90 at
# 0.1 m (the paper's +-5 % band).
#   tacsim sweep scenarios/sweeps/friction_force.yaml -j 2
name: friction_force
base: ../paper/set2_line_0deg.yaml
trials: 2
set: {faults: []}
metric: on_track_0.1_p90
axes:
  wall.friction: {from: 0.2, to: 1.2, steps: 4, log: true}
  mission.d_setpoint_m: [-0.002, -0.004, -0.006]
