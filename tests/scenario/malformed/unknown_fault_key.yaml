# expected error: 4:18: faults[0].severty: unknown key 'severty'; did you mean 'severity'?
name: unknown_fault_key
faults:
  - {type: slip, severty: 0.5}
