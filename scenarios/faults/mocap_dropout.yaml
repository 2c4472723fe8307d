# Motion capture stops reaching the vehicle for 0.3 s while it follows the path (the mocap system
# still records: the log's ground truth is complete). The flight controller holds its last
# position and velocity and flies blind; the body strays ~7 mm and comes back, the mission
# completes. A dropout longer than flight_control.mocap_timeout_s (0.5 s) ends the run with
# "position feedback lost" (faults_integration_tests.FaultFlight.ShortMocapDropoutIs...).
name: fault_mocap_dropout
seed: 1
duration_s: 60
mission:
  trajectory: {type: line, speed_mps: 0.1, length_m: 0.6}
faults:
  - {type: mocap_dropout, anchor: path_start, start_s: 2.0, end_s: 2.3}
# regression bands: the mission completes and the odometry, which needs no motion capture, is
# untouched; the dropout's own effect (the body's excursion) is not a metrics.json figure and is
# asserted by the integration test named above
expect:
  on_track_pct: {band: 3, min_length_m: 0.1}
  coverage_pct: {min: 95}
