# tacsim_scenario_types: the plain Scenario struct (header only, no YAML).
add_library(tacsim_scenario_types INTERFACE)
# the parameter headers scenario/scenario.h and scenario/model_params.h, generated from their
# schemas (cmake/TacsimParams.cmake); scenario.h includes the other sections' headers
tacsim_param_headers(tacsim_scenario_types scenario.yaml model_params.yaml)
target_link_libraries(tacsim_scenario_types INTERFACE tacsim_core)
# tacsim_scenario: YAML <-> Scenario with file:line:col errors; the only user of yaml-cpp.
# (tacsim_metrics for the names `expect:` may bound)
add_library(tacsim_scenario
  bag_mapping_file.cc
  diagnostics.cc
  did_you_mean.cc
  envelope.cc
  envelope_draw.cc
  hardware_mirror.cc
  scenario_geometry.cc
  scenario_io.cc
  scenario_overrides.cc
  scenario_reference.cc
  scenario_validate.cc
  sweep_design.cc
  sweep_spec.cc
  sweep_validate.cc
  yaml_file_reader.cc
  yaml_format.cc
  yaml_read_archive.cc
  yaml_write_archive.cc)
target_link_libraries(tacsim_scenario PUBLIC tacsim_scenario_types tacsim_metrics tacsim_control tacsim_faults
                      tacsim_sensors yaml-cpp)
tacsim_target_warnings(tacsim_scenario)
