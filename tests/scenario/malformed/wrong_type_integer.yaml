# expected error: 3:9: trials: expected an integer, got '2.5'
name: wrong_type_integer
trials: 2.5
