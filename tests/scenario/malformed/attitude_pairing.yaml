# expected error: 4:21: estimator.attitude_pairing: unknown attitude pairing 'midpoint'; valid values: held, window_mean
name: attitude_pairing
estimator:
  attitude_pairing: midpoint
