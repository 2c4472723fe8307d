# scenarios/faults/slip.yaml flown with mission.feedback: tactile and motion capture dropped from
# the first contact: the vehicle flies where the odometry believes it is. The X19 loses
# half its rolling for 4 s, the odometry reads the path short, and the controller keeps flying
# until the odometry has the commanded length: the true TCP ends ~0.40 m beyond the commanded end
# point (TCP tracking RMS 0.25 m, against 7 mm with the mocap feedback, where only the estimate
# is short). The drift is in the true path, where the metrics see it.
name: fault_slip_tactile
seed: 1
duration_s: 60
mission:
  feedback: tactile
  trajectory: {type: line, speed_mps: 0.1, length_m: 0.6}
faults:
  - {type: slip, anchor: path_start, start_s: 1.0, end_s: 5.0, severity: 0.5, ball: x19}
  - {type: mocap_dropout, anchor: contact, start_s: 0.0}
expect:
  # measured 0.254 m and 0.430 m: the slip shows in the path flown
  tcp_tracking_rms_m: {min: 0.15}
  tcp_tracking_max_m: {min: 0.3}
  # the fed position is as wrong as the odometry (0.394 m): the filter cannot see slip either
  feedback_body_error_final_m: {min: 0.2}
