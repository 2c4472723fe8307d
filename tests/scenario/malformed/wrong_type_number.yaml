# expected error: 5:14: sensors.trackball.rate_hz: expected a number, got 'fast'
name: wrong_type_number
sensors:
  trackball:
    rate_hz: fast
