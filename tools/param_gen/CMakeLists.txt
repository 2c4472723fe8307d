# The parameter-header generator (param_gen.cc): built first, run by tacsim_param_headers()
# (cmake/TacsimParams.cmake) on each schema. Standard C++ only (no yaml-cpp: the onboard-only
# build generates the estimator's and controller's headers and has no YAML library).
add_executable(tacsim_param_gen param_gen.cc)
tacsim_target_warnings(tacsim_param_gen)
