name: bad_rate
sensors:
  trackball: {rate_hz: 30}
