# expected error: 5:1: malformed YAML: end of sequence flow not found
name: malformed_flow
wall:
  position_m: [0.0, 2.0
