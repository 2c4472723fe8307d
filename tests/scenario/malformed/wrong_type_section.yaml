# expected error: 3:7: wall: expected a map of keys, got '2.0'
name: wrong_type_section
wall: 2.0
