# A short line mission for the metrics/replay/report/calibrate integration tests: take-off,
# approach, contact, alignment, 0.4 m along a 0 deg wall, depart, land.
name: metrics_line
seed: 1
duration_s: 45
mission:
  trajectory: {type: line, length_m: 0.4}
