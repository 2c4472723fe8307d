# Table II set 2: line on a 0 deg wall with 2-point yaw alignment and distance control, 8 trials.
name: set2_line_0deg
paper_set: set2
seed: 201
trials: 8
duration_s: 90
wall: {yaw_deg: 0, position_m: [0.0, 2.0], friction: 0.8}
randomize: {wall_yaw_deg: 2.0, initial_yaw_deg: 4.0, friction: 0.1}
mission:
  alignment: true
  distance_control: true
  trajectory: {type: line, speed_mps: 0.1, length_m: 1.0, direction_deg: 0}
