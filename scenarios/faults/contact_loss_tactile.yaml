# scenarios/faults/contact_loss.yaml flown with mission.feedback: tactile and motion capture
# dropped from the first contact on. The push-off ends the contact; the vehicle flies
# on the IMU alone (estimator.inertial.hold_s bounds it: 10 s), re-approaches along the wall
# normal, regains contact 7.3 s after losing it and finishes the path. What the IMU could not see
# stays: the fed body position ends 95 mm off the truth (the odometry alone 148 mm: it missed
# the sideways motion during the loss; the filter re-anchors it to the IMU at the re-contact).
# With hold_s shorter than the re-approach (6 s here) the run fails with "position feedback
# lost: no tactile fix" (docs/results/contact-based-flight.md).
name: fault_contact_loss_tactile
seed: 1
duration_s: 60
mission:
  feedback: tactile
  trajectory: {type: line, speed_mps: 0.1, length_m: 0.6}
faults:
  - {type: contact_loss, start_s: 19.7, end_s: 21.2, push_force_n: 6.0}
  - {type: mocap_dropout, anchor: contact, start_s: 0.0}
expect:
  coverage_pct: {max: 80}
  feedback_body_error_final_m: {min: 0.03, max: 0.15}
