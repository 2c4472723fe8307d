# expected error: 4:12: physics.rate_hz: 1024 Hz does not divide 1000000 (the physics step must be a whole number of microseconds)
name: physics_rate
physics:
  rate_hz: 1024
