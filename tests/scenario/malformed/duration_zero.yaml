# expected error: 3:13: duration_s: must be > 0, got 0
name: duration_zero
duration_s: 0
