# a tiny line mission (0.2 m) for the Slurm test (tests/cluster)
name: cluster_a
seed: 11
trials: 2
duration_s: 35
randomize: {wall_yaw_deg: 2.0, initial_yaw_deg: 2.0}
mission:
  # the approach flies wherever the vehicle stood (the heading jitter reaches the wall), as the
  # hand-placed take-offs of the paper's flights
  approach_heading: takeoff
  trajectory: {type: line, length_m: 0.2, speed_mps: 0.1}
