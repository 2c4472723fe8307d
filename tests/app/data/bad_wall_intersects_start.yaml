name: bad_wall
wall:
  position_m: [0.0, 0.3]
