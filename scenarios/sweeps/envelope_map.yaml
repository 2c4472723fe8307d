# The operating envelope of the wall follower: does the mission complete, and how much of the path
# is covered, as the wall turns away from the take-off heading and the path speeds up? The
# README's envelope (+-25 deg, 0.03-0.5 m/s) keeps 5 deg of margin to the crashes measured near
# 30-35 deg; this map shows where they start.
#   tacsim sweep scenarios/sweeps/envelope_map.yaml -j 2
name: envelope_map
base: ../examples/quick_line.yaml
trials: 1
set: {duration_s: 90}
metric: coverage_pct
axes:
  wall.yaw_deg: [0, 10, 20, 25, 27, 29, 32, 35]
  mission.trajectory.speed_mps: [0.05, 0.1, 0.25, 0.5]
