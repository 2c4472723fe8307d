# The coarse version of scenarios/sweeps/approach_stiffness_yaw.yaml for the soak label: the
# envelope's spring stiffness (soft to stiff) against wall yaw, with the -15/-16 deg walls where
# soft springs once turned the approach turn the wrong way into the wall. One trial a point.
name: approach_map_coarse
base: ../../scenarios/examples/quick_line.yaml
trials: 1
set:
  mission.trajectory.type: circle
  mission.trajectory.radius_m: 0.2
  mission.trajectory.speed_mps: 0.1
  randomize.initial_yaw_deg: 20
  duration_s: 90
metric: coverage_pct
axes:
  end_effector.spring_stiffness_npm: [200, 280, 440, 760, 1200]
  wall.yaw_deg: [-25, -20, -16, -15, -13, -10, -5, 0, 5, 10, 15, 20, 25]
