# tacsim_faults: the scenario's fault schedule and per-tick fault draws (slip, tick loss, sample
# drop, encoder read failure, contact loss, sensor bias). MuJoCo-free: it hands the sensor models
# their SensorFaults and src/sim a PhysicsFaults to apply to the model.
add_library(tacsim_faults
  fault_injector.cc
  fault_rules.cc
  fault_type.cc
  slip_duty_cycle.cc)
# the parameter header faults/fault_spec.h, generated from its schema (cmake/TacsimParams.cmake)
tacsim_param_headers(tacsim_faults fault_spec.yaml)
target_link_libraries(tacsim_faults PUBLIC tacsim_core tacsim_sensors)
tacsim_target_warnings(tacsim_faults)
