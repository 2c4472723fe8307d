# A tiny sweep for the sweep and Slurm tests: the 0.2 m line of tests/batch at two wall angles,
# 2 trials per point (the same seeds 11, 12 at both points).
name: tiny_sweep
base: ../../batch/data/tiny_a.yaml
trials: 2
axes:
  wall.yaw_deg: [0, 8]
