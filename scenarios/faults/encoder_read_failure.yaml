# Rotary read failures (the authors' joint-encoder firmware): a failed servo read returns raw 0, which the firmware
# turns into theta = +14.59 deg (zero offset 3930) with a matching velocity spike. Drawn per joint
# message (25 Hz) inside the window.
name: fault_encoder_read_failure
seed: 1
duration_s: 60
mission:
  trajectory: {type: line, speed_mps: 0.1, length_m: 0.6}
faults:
  - {type: encoder_read_failure, start_s: 18.7, end_s: 22.7, probability: 0.1}
# regression bands: a failed read gives theta = +14.59 deg, so gamma_SB,est = -14.59 deg for that
# sample (nominal min ~0 deg); positions are unaffected
expect:
  yaw_error_deg_min: {max: -10}
  on_track_pct: {band: 10, min_length_m: 0.25}
