tacsim_add_test(NAME sensors_unit_tests
  SOURCES
    trackball_sensor_test.cc
    joint_encoder_sensor_test.cc
    imu_sensor_test.cc
    attitude_filter_test.cc
    mocap_sensor_test.cc
    sensor_suite_test.cc
    no_allocation_test.cc
  LIBS tacsim_sensors
  LABELS unit)
