# expected error: 4:32: expect.coverage_pct.max: max 50 is below min 90
name: expect_band
expect:
  coverage_pct: {min: 90, max: 50}
