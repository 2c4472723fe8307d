name: bad_batch_band
trials: 2
expect_batch:
  coverage_pct: {min: 95, max: 90}
