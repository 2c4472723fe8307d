# expected error: 4:24: sensors.trackball.rate_hz: 30 Hz does not divide the 1000 Hz physics rate (the period must be a whole number of ticks); nearest valid rates: 25 Hz, 40 Hz
name: rate_not_dividing
sensors:
  trackball: {rate_hz: 30}
