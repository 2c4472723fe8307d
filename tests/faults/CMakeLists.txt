tacsim_add_test(NAME faults_unit_tests
  SOURCES fault_injector_test.cc
  LIBS tacsim_faults
  LABELS unit)
tacsim_add_test(NAME faults_integration_tests
  SOURCES fault_flight_test.cc
  LIBS tacsim_sim tacsim_scenario
  LABELS integration
  TIMEOUT 600)
# slip severity over the operating envelope on the kinematic-driver rig (scripts/slip-grid: more)
tacsim_add_test(NAME faults_slip_grid_tests
  SOURCES slip_grid_test.cc
  LIBS tacsim_sim
  LABELS integration
  TIMEOUT 600)
