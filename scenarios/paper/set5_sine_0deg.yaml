# Table II set 5: sine (amplitude 0.2 m, wavelength 1 m, 0.1 m/s lateral) on a 0 deg wall,
# alignment and distance control NOT enabled, 6 trials.
name: set5_sine_0deg
paper_set: set5
seed: 501
trials: 6
duration_s: 90
wall: {yaw_deg: 0, position_m: [0.0, 2.0], friction: 0.8}
randomize: {wall_yaw_deg: 2.0, initial_yaw_deg: 4.0, friction: 0.1}
mission:
  alignment: false
  distance_control: false
  trajectory: {type: sine, speed_mps: 0.1, length_m: 1.0, amplitude_m: 0.2, wavelength_m: 1.0}
