# expected error: 4:18: estimator.median_window: must be an odd number in 1..9 (1 = off), got 4
name: median_window_even
estimator:
  median_window: 4
