# expected error: 3:9: trials: must be >= 1, got 0
name: trials_zero
trials: 0
