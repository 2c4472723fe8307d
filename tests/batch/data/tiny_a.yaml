# a tiny line mission (0.2 m) for the batch tests
name: tiny_a
seed: 11
trials: 2
duration_s: 35
randomize: {wall_yaw_deg: 2.0, initial_yaw_deg: 2.0}
mission:
  trajectory: {type: line, length_m: 0.2, speed_mps: 0.1}
