# Table II set 3: line on a +15 deg wall (large initial angle), alignment and distance control,
# 4 trials.
name: set3_line_15deg
paper_set: set3
seed: 301
trials: 4
duration_s: 120
wall: {yaw_deg: 15, position_m: [0.0, 2.0], friction: 0.8}
randomize: {wall_yaw_deg: 1.0, initial_yaw_deg: 2.0, friction: 0.1}
mission:
  alignment: true
  distance_control: true
  trajectory: {type: line, speed_mps: 0.1, length_m: 1.0, direction_deg: 0}
