# Contact loss: a push-off force on the body, along the wall normal away from the wall, for the
# window (a gust or a bump). The ball leaves the wall, ticks stop, the mission goes to
# LOST_CONTACT, re-approaches along -y_S and resumes FOLLOW; coverage drops.
name: fault_contact_loss
seed: 1
duration_s: 60
mission:
  trajectory: {type: line, speed_mps: 0.1, length_m: 0.6}
faults:
  - {type: contact_loss, start_s: 19.7, end_s: 21.2, push_force_n: 6.0}
# regression bands: the push-off loses contact (nominal coverage ~99 %), the mission recovers
# and completes (status ok), and the odometry misses the lost stretch
expect:
  coverage_pct: {max: 80}
  tcp_error_final_m: {min: 0.03}
