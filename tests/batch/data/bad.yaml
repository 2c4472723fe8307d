# a bad scenario: an unknown key
name: bad
seed: 1
duration_s: 35
mission:
  trajectori: {type: line}
