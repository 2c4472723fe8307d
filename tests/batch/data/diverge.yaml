# negative rate gains (positive feedback): the vehicle flips after take-off, `tacsim run` fails
name: diverge
seed: 31
trials: 1
duration_s: 35
flight_control: {rate_p: [-50, -50, -50]}
mission:
  trajectory: {type: line, length_m: 0.2, speed_mps: 0.1}
