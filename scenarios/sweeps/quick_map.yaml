# The smallest useful map, and the timing target of `tacsim sweep` (docs/sweep.md): paper set 2's
# 0 deg line without its fault windows, wall yaw x path speed on a 2 x 3 grid, 2 trials per point.
#   tacsim sweep scenarios/sweeps/quick_map.yaml -j 2 --timing
name: quick_map
base: ../paper/set2_line_0deg.yaml
trials: 2
set: {faults: []}
axes:
  wall.yaw_deg: [0, 10]
  mission.trajectory.speed_mps: [0.05, 0.1, 0.2]
