# expected error: 4:15: sensors.trackball.rate_hzz: unknown key 'rate_hzz'; did you mean 'rate_hz'?
name: unknown_key
sensors:
  trackball: {rate_hzz: 20}
