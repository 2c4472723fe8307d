# Table II set 1: line on a 0 deg wall, alignment and distance control NOT enabled (fixed yaw,
# no PID), 7 trials.
name: set1_line_0deg
paper_set: set1
seed: 101
trials: 7
duration_s: 90
wall: {yaw_deg: 0, position_m: [0.0, 2.0], friction: 0.8}
randomize: {wall_yaw_deg: 2.0, initial_yaw_deg: 4.0, friction: 0.1}
mission:
  alignment: false
  distance_control: false
  trajectory: {type: line, speed_mps: 0.1, length_m: 1.0, direction_deg: 0}
