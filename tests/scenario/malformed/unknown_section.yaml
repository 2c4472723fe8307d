# expected error: 3:1: sensor: unknown key 'sensor'; did you mean 'sensors'?
name: unknown_section
sensor:
  trackball: {rate_hz: 20}
