# tacsim_control: mission, wall following and the PX4-like flight controller (paper section IV).
# Depends on tacsim_core and Eigen only (checked by tests/build_isolation).
add_library(tacsim_control
  contact_detector.cc
  distance_pid.cc
  flight_control_rules.cc
  flight_controller.cc
  mission.cc
  mission_rules.cc
  mission_types.cc
  mission_wall_frame.cc
  mixer.cc
  state_filter.cc
  trajectory.cc
  turn_clearance.cc
  yaw_aligner.cc)
# the parameter headers control/mission_params.h and control/flight_control_params.h, generated
# from their schemas (cmake/TacsimParams.cmake)
tacsim_param_headers(tacsim_control mission_params.yaml flight_control_params.yaml mission_names.yaml)
target_link_libraries(tacsim_control PUBLIC tacsim_core)
tacsim_target_warnings(tacsim_control)
