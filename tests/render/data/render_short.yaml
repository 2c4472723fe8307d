# a short line mission for the render tests: the tests render only the first seconds (take-off)
name: render_short
seed: 3
duration_s: 2
mission:
  trajectory: {type: line, length_m: 0.2, speed_mps: 0.1}
