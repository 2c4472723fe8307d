# expected error: 4:14: mission.alignment: expected true or false, got 'sometimes'
name: wrong_type_bool
mission:
  alignment: sometimes
