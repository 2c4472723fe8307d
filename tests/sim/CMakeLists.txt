tacsim_add_test(NAME sim_integration_tests
  SOURCES plant_test.cc rolling_contact_test.cc
  LIBS tacsim_sim
  LABELS integration)
