# A short line on a 0 deg wall: the quickest full mission (take-off, approach, contact,
# alignment, 0.5 m along the wall, depart, land).
name: quick_line
seed: 1
duration_s: 60
mission:
  trajectory: {type: line, speed_mps: 0.1, length_m: 0.5}
