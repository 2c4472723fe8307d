# seed for fuzz_scenario: anchors, aliases, flow style, tags and a block scalar
name: &n anchors
wall: &w {yaw_deg: !!float 10, position_m: [0.0, 2.0], friction: 0.8}
vehicle:
  start_position_m: &p [0.0, 0.0, 0.0]
faults:
  - {type: tick_loss, start_s: 20, end_s: 30, probability: 0.1}
  - type: sample_drop
    probability: 0.05
expect:
  coverage_pct: {min: 90}
paper_set: |
  not a number
