# expected error: 4:28: faults[0].severity: must be in [0, 1], got 2
name: fault_severity
faults:
  - {type: slip, severity: 2}
