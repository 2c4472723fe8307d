# The sweep of `sweep.mcap` (tests/sweep/check_sweep.sh): the 0.2 m line of tests/batch at two
# wall angles, one trial per point, each run with run.mcap.
name: mcap_sweep
base: ../../batch/data/tiny_a.yaml
trials: 1
axes:
  wall.yaw_deg: [0, 8]
