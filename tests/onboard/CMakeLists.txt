tacsim_add_test(NAME onboard_unit_tests
  SOURCES flight_stack_test.cc flight_record_test.cc
  LIBS tacsim_onboard
  LABELS unit)
