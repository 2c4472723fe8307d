# tacsim_onboard: the onboard flight stack, the whole composition that runs on the vehicle
# (estimation path, mission, state filter, tactile-inertial filter, flight controller). Depends on
# tacsim_estimator, tacsim_control and Eigen only (checked by tests/build_isolation).
add_library(tacsim_onboard estimation_path.cc flight_stack.cc flight_record.cc)
target_link_libraries(tacsim_onboard PUBLIC tacsim_estimator tacsim_control)
tacsim_target_warnings(tacsim_onboard)
