tacsim_add_test(NAME control_unit_tests
  SOURCES
    trajectory_test.cc
    contact_detector_test.cc
    yaw_aligner_test.cc
    distance_pid_test.cc
    mission_wall_frame_test.cc
    mission_params_test.cc
    mission_test.cc
    mission_alloc_test.cc
    mission_reset_test.cc
    turn_clearance_test.cc
  LIBS tacsim_control
  LABELS unit)
