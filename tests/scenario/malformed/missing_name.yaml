# expected error: 2:1: name: missing required key 'name'
seed: 3
duration_s: 60
