# expected error: 4:1: seed: duplicate key 'seed' (first given at line 3)
name: duplicate_key
seed: 1
seed: 2
