# a short line mission on a 0 deg wall: the smoke test of `tacsim run`
name: short_line
seed: 7
duration_s: 45
mission:
  trajectory: {type: line, length_m: 0.3, speed_mps: 0.1}
