# The approach over the declared envelope's wall friction (its ends and three values between,
# denser where the balls come close to sliding) and wall yaw (1 deg steps),
# 2 trials a point with the take-off heading jittered by +-20 deg: a 0.2 m circle at 0.1 m/s
# (quick_line's mission otherwise), the companion of approach_stiffness_yaw.yaml
# (docs/results/envelope.md, "Approach turn map").
#   tacsim sweep scenarios/sweeps/approach_friction_yaw.yaml -j 2
name: approach_friction_yaw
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
  wall.friction: [0.2, 0.3, 0.5, 0.8, 1.5]
  wall.yaw_deg: {from: -25, to: 25, steps: 51}
