tacsim_add_test(NAME faults_unit_tests
  SOURCES fault_injector_test.cc slip_calibration_test.cc
  LIBS tacsim_faults
  LABELS unit)
tacsim_add_test(NAME faults_integration_tests
  SOURCES fault_flight_test.cc
  LIBS tacsim_sim tacsim_scenario
  LABELS integration
  TIMEOUT 600)
