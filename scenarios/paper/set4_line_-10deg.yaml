# Table II set 4: line on a -10 deg wall, alignment and distance control, 7 trials.
name: set4_line_-10deg
paper_set: set4
seed: 401
trials: 7
duration_s: 120
wall: {yaw_deg: -10, position_m: [0.0, 2.0], friction: 0.8}
randomize: {wall_yaw_deg: 1.0, initial_yaw_deg: 2.0, friction: 0.1}
mission:
  alignment: true
  distance_control: true
  trajectory: {type: line, speed_mps: 0.1, length_m: 1.0, direction_deg: 0}
