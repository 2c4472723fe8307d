# tacsim_sensors: ground truth -> quantised, noisy, rate-limited samples. Eigen only.
add_library(tacsim_sensors
  attitude_filter.cc
  imu_sensor.cc
  joint_encoder_sensor.cc
  mocap_sensor.cc
  sensor_rate.cc
  sensor_rules.cc
  sensor_suite.cc
  trackball_sensor.cc)
# the parameter header sensors/sensor_params.h, generated from its schema
# (cmake/TacsimParams.cmake)
tacsim_param_headers(tacsim_sensors sensor_params.yaml)
target_link_libraries(tacsim_sensors PUBLIC tacsim_core)
tacsim_target_warnings(tacsim_sensors)
