# expected error: 4:15: wall.position_m: expected a sequence of 2 numbers, got 3 elements
name: wrong_length
wall:
  position_m: [0.0, 2.0, 0.0]
