# a sweep with a misspelt axis key and a friction the checks refuse: both reported, nothing runs
base: ../../batch/data/tiny_a.yaml
axes:
  wall.yaw_dge: [0, 5]
  wall.friction: [0.8, -1]
