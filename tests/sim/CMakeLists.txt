tacsim_add_test(NAME sim_integration_tests
  SOURCES plant_test.cc rolling_contact_test.cc wall_clearance_test.cc bearing_friction_test.cc
  LIBS tacsim_sim
  LABELS integration)
tacsim_add_test(NAME closed_loop_integration_tests
  SOURCES closed_loop_test.cc
  LIBS tacsim_sim tacsim_scenario
  LABELS integration
  TIMEOUT 600)
# the whole tick loop allocates nothing after initialisation (operator new / malloc counting hooks)
tacsim_add_test(NAME loop_alloc_tests
  SOURCES loop_alloc_test.cc
  LIBS tacsim_sim tacsim_scenario
  LABELS integration)
# the mutation check's estimator-configuration defects, applied by the simulator
tacsim_add_test(NAME sim_unit_tests
  SOURCES estimator_defects_test.cc
  LIBS tacsim_sim
  LABELS unit)
# contact-based flight control: the paper sets on the tactile feedback, mocap dropped
tacsim_add_test(NAME tactile_feedback_integration_tests
  SOURCES tactile_feedback_test.cc
  LIBS tacsim_sim tacsim_scenario
  LABELS integration
  TIMEOUT 600)
# the flight stack holds the whole onboard software: a twin fed the sensor samples flies the same
tacsim_add_test(NAME flight_stack_integration_tests
  SOURCES flight_stack_twin_test.cc
  LIBS tacsim_sim tacsim_scenario
  LABELS integration
  TIMEOUT 300)
# the approach turn on a wall where the first touch pushes the body the wrong way
tacsim_add_test(NAME approach_turn_integration_tests
  SOURCES approach_turn_test.cc
  LIBS tacsim_sim tacsim_scenario
  LABELS integration
  TIMEOUT 300)
