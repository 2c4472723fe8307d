# expected error: 2:1: expected a map of keys at the top level, got a sequence
- name: not_a_map
- seed: 1
