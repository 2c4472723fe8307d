# tacsim_estimator: the onboard tactile odometry (paper section III). Depends on tacsim_core and
# Eigen only: no MuJoCo, no yaml-cpp, no GL, no file I/O (checked by tests/build_isolation).
add_library(tacsim_estimator
  estimator_rules.cc
  slip_detector.cc
  tactile_inertial_filter.cc
  tactile_odometry.cc)
target_link_libraries(tacsim_estimator PUBLIC tacsim_core)
tacsim_target_warnings(tacsim_estimator)
