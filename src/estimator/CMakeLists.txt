# tacsim_estimator: the onboard tactile odometry (paper section III). Depends on tacsim_core and
# Eigen only: no MuJoCo, no yaml-cpp, no GL, no file I/O (checked by tests/build_isolation).
add_library(tacsim_estimator
  estimator_rules.cc
  slip_detector.cc
  tactile_inertial_filter.cc
  tactile_odometry.cc)
# the parameter headers estimator/estimator_params.h and estimator/tactile_inertial_params.h,
# generated from their schemas (cmake/TacsimParams.cmake)
tacsim_param_headers(tacsim_estimator estimator_params.yaml tactile_inertial_params.yaml)
target_link_libraries(tacsim_estimator PUBLIC tacsim_core)
tacsim_target_warnings(tacsim_estimator)
