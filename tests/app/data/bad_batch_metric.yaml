name: bad_batch_metric
trials: 2
expect_batch:
  on_track_pct@0.1.p50: {band: 2}
  yaw_error_mean: {band: 2}
