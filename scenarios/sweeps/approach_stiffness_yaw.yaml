# Does every approach end in a completed mission, whatever the spring and the wall's angle? A
# 0.2 m circle at 0.1 m/s (quick_line's mission otherwise) over the declared envelope's spring
# stiffness (40 N/m steps) and wall yaw (1 deg steps), 2 trials a point with the take-off
# heading jittered by +-20 deg: soft springs on walls near -15 deg once turned the approach turn
# the wrong way into the wall (docs/results/envelope.md, "Approach turn map").
#   tacsim sweep scenarios/sweeps/approach_stiffness_yaw.yaml -j 2 --metric completed_pct
name: approach_stiffness_yaw
base: ../examples/quick_line.yaml
trials: 2
set:
  mission.trajectory.type: circle
  mission.trajectory.radius_m: 0.2
  mission.trajectory.speed_mps: 0.1
  randomize.initial_yaw_deg: 20
  duration_s: 90
metric: coverage_pct
axes:
  end_effector.spring_stiffness_npm: {from: 200, to: 1200, steps: 26}
  wall.yaw_deg: {from: -25, to: 25, steps: 51}
