# expected error: 5:18: faults[0].probability: must be in [0, 1], got 1.5
name: fault_probability
faults:
  - type: tick_loss
    probability: 1.5
