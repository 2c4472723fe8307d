# tacsim_scenario_types: the plain Scenario struct (header only, no YAML).
add_library(tacsim_scenario_types INTERFACE)
target_link_libraries(tacsim_scenario_types INTERFACE tacsim_core)
# tacsim_scenario: YAML <-> Scenario with file:line:col errors; the only user of yaml-cpp.
# (tacsim_metrics for the names `expect:` may bound)
tacsim_library(tacsim_scenario tacsim_scenario_types tacsim_metrics tacsim_control yaml-cpp)
