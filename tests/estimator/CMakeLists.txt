# estimator: median filter, the paper's equations by hand, reproduced paths, contact handling,
# parameter validation, and the no-allocation hot path
tacsim_add_test(NAME estimator_unit_tests
  SOURCES
    median_filter_test.cc
    equations_test.cc
    path_test.cc
    contact_test.cc
    params_test.cc
    no_alloc_test.cc
    slip_detector_test.cc
    dual_ball_test.cc
    tilt_compensation_test.cc
    tactile_inertial_filter_test.cc
    attitude_pairing_test.cc
    reset_test.cc
  LIBS tacsim_estimator
  LABELS unit)
